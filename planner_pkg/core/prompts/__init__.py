"""Prompt templates shipped as package data, one file per strategy, loaded by name.

A template file starts with a YAML front matter between `---` lines and continues with the
prompt text. `{name}` placeholders are filled by `Template.render`; any other brace in the
text is left alone. Front-matter keys: `description`, `kind`, `output` (`plan`, or
`continuation` when the reply continues the first call), `stop`, `max_tokens`.

The prompting strategies are the registry of this folder: every file with `kind: strategy`
is one, ordered by its `order` key; `strategies()` lists them for the planner, the nodes, the
CLI and the docs. A strategy's front matter also carries its settings: `samples: N` (draw N
replies at the sampling temperature and vote per object), `scoring: true` (the strategy can
choose by log-probability, `choice='score'`), and `paper:` (the paper's gemini-1.0-pro
figures, shown beside ours). A new strategy is one `.txt` file here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import functools
from importlib import resources
import re
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple

import yaml

from planner_pkg.core.errors import LLMConfigError
from planner_pkg.core.types import Placement

_PLACEHOLDER = re.compile(r'\{([a-z_]+)\}')


@dataclass(frozen=True)
class Template:
    """One prompt template: its text, the placeholders it needs and its model settings."""

    name: str
    text: str
    meta: Dict[str, Any] = field(default_factory=dict)

    @property
    def placeholders(self) -> Tuple[str, ...]:
        """Return the placeholder names of the text, in order of first use."""
        return tuple(dict.fromkeys(_PLACEHOLDER.findall(self.text)))

    @property
    def stop(self) -> List[str]:
        """Return the stop sequences the template asks for."""
        return list(self.meta.get('stop') or [])

    @property
    def max_tokens(self) -> int:
        """Return the token budget of the reply."""
        return int(self.meta.get('max_tokens', 512))

    @property
    def output(self) -> str:
        """Return 'continuation' (the reply continues the first call) or 'plan'."""
        return str(self.meta.get('output', 'plan'))

    @property
    def samples(self) -> Optional[int]:
        """Return how many replies the strategy votes over (None: one reply, no vote)."""
        samples = self.meta.get('samples')
        return None if samples is None else max(1, int(samples))

    @property
    def scoring(self) -> bool:
        """Return True when the strategy can choose receptacles by log-probability."""
        return bool(self.meta.get('scoring', False))

    @property
    def paper(self) -> Dict[str, float]:
        """Return the paper's figures for the strategy (single, conflicting, refined, ...)."""
        return dict(self.meta.get('paper') or {})

    def render(self, **values: Any) -> str:
        """Return the text with every placeholder filled; a missing value is a KeyError."""
        missing = [p for p in self.placeholders if p not in values]
        if missing:
            raise KeyError(f'template {self.name!r} needs {", ".join(missing)}')
        return _PLACEHOLDER.sub(
            lambda m: str(values[m.group(1)]) if m.group(1) in values else m.group(0), self.text)


def available() -> List[str]:
    """Return the names of the shipped templates."""
    return sorted(entry.name[:-4] for entry in resources.files(__name__).iterdir()
                  if entry.name.endswith('.txt'))


@functools.lru_cache(maxsize=None)
def strategies() -> Tuple[str, ...]:
    """Return the names of the prompting strategies (templates of kind `strategy`), in order."""
    found = [load_template(name) for name in available()]
    ranked = sorted((t for t in found if t.meta.get('kind') == 'strategy'),
                    key=lambda t: (int(t.meta.get('order', 99)), t.name))
    return tuple(t.name for t in ranked)


def strategy_template(name: str) -> Template:
    """Return the template of strategy `name`; raise LLMConfigError for an unknown one."""
    if name not in strategies():
        raise LLMConfigError(f'unknown strategy {name!r}; choose one of '
                             f'{", ".join(strategies())}.')
    return load_template(name)


@functools.lru_cache(maxsize=None)
def load_template(name: str) -> Template:
    """Return the shipped template `name` (e.g. 'few_shot', 'summary', 'replan')."""
    resource = resources.files(__name__).joinpath(f'{name}.txt')
    if not resource.is_file():
        raise KeyError(f'no prompt template {name!r}; shipped: {", ".join(available())}')
    return parse_template(name, resource.read_text(encoding='utf-8'))


def parse_template(name: str, raw: str) -> Template:
    """Split a template file into its front matter and its text (one final newline dropped)."""
    meta: Dict[str, Any] = {}
    body = raw
    if raw.startswith('---\n'):
        end = raw.find('\n---\n', 4)
        if end == -1:
            raise ValueError(f'template {name!r}: front matter is not closed by ---')
        meta = yaml.safe_load(raw[4:end]) or {}
        body = raw[end + 5:]
    if body.endswith('\n'):
        body = body[:-1]
    return Template(name, body, meta)


def quote_list(names: Iterable[str]) -> str:
    """Return names in the prompts' list syntax: ["a", "b"]."""
    return '[' + ', '.join(f'"{n}"' for n in names) + ']'


def calls(placements: Sequence[Placement]) -> str:
    """Return placements as `pick_and_place("object", "receptacle")` lines."""
    return '\n'.join(p.as_call() for p in placements)
