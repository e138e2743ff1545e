"""Deterministic backends for tests and benchmarks: canned rules and recorded replies.

A scripted file (YAML or JSON) looks like::

    prompts:                 # exact prompt -> reply (checked first)
      "the whole prompt": "reply"
    rules:                   # the first rule that matches the prompt answers
      - contains: 'objects = ["mug"'    # substring of the prompt
        reply: ' "shelf")'
      - endswith: 'pick_and_place("cup",'  # how the prompt ends
        reply: ' "sink")'
      - regex: 'Summary: .*toys'         # re.search over the prompt
        replies: ['one', 'two']          # successive calls cycle through the list
    default: ''              # optional; without it an unmatched prompt is an error
"""

from __future__ import annotations

from dataclasses import dataclass
import json
import os
import re
import threading
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple

import yaml

from planner_pkg.core.errors import LLMConfigError, NoRecordedReplyError
from planner_pkg.core.llm.base import BackendOptions, prompt_digest, setting, truncate_at_stop


def _read_structured(path: str) -> Any:
    try:
        with open(path, encoding='utf-8') as stream:
            text = stream.read()
    except OSError as exc:
        raise LLMConfigError(f'cannot read the reply file {path} ({exc.strerror}).') from exc
    try:
        if path.endswith('.json'):
            return json.loads(text)
        return yaml.safe_load(text)
    except (ValueError, yaml.YAMLError) as exc:
        raise LLMConfigError(f'the reply file {path} is not valid JSON/YAML: {exc}') from exc


class _Rule:
    def __init__(self, spec: Mapping[str, Any], where: str) -> None:
        if not isinstance(spec, Mapping):
            raise LLMConfigError(f'{where}: a rule must be a mapping.')
        self.contains = spec.get('contains')
        self.endswith = spec.get('endswith')
        pattern = spec.get('regex')
        try:
            self.regex = re.compile(pattern, re.S) if pattern else None
        except re.error as exc:
            raise LLMConfigError(f'{where}: bad regex {pattern!r} ({exc}).') from exc
        if self.contains is None and self.regex is None and self.endswith is None:
            raise LLMConfigError(f"{where}: a rule needs 'contains', 'endswith' or 'regex'.")
        replies = spec.get('replies')
        if replies is None:
            if 'reply' not in spec:
                raise LLMConfigError(f"{where}: a rule needs 'reply' or 'replies'.")
            replies = [spec['reply']]
        if not isinstance(replies, list) or not replies:
            raise LLMConfigError(f"{where}: 'replies' must be a non-empty list.")
        self.replies = [str(r) for r in replies]
        self.calls = 0

    def matches(self, prompt: str) -> bool:
        if self.contains is not None and str(self.contains) not in prompt:
            return False
        if self.endswith is not None and not prompt.endswith(str(self.endswith)):
            return False
        return self.regex is None or bool(self.regex.search(prompt))

    def next_reply(self) -> str:
        reply = self.replies[self.calls % len(self.replies)]
        self.calls += 1
        return reply


@dataclass
class ScriptedOptions(BackendOptions):
    """Settings of the scripted backend: canned replies from a file."""

    scripted_file: str = setting('', 'Replies file of the scripted backend (YAML or JSON).')

    @classmethod
    def create(cls, **kwargs: Any) -> 'ScriptedLLM':
        """Build a `ScriptedLLM`."""
        return ScriptedLLM(**kwargs)

    def kwargs(self) -> Dict[str, Any]:
        """Return the constructor keywords; the file is required."""
        if not self.scripted_file:
            raise LLMConfigError('the scripted backend needs its replies file '
                                 '(parameter scripted_file, flag --scripted-file).')
        return {'path': self.scripted_file}


class ScriptedLLM:
    """Answer from canned rules, exact prompts or a Python function; deterministic.

    `calls` records every (prompt, stop, max_tokens, temperature) it was asked, for tests.
    """

    name = 'scripted'

    def __init__(self, path: Optional[str] = None, rules: Optional[Sequence[Mapping]] = None,
                 prompts: Optional[Mapping[str, str]] = None, default: Optional[str] = None,
                 reply_fn: Optional[Callable[[str], Optional[str]]] = None,
                 scores: Optional[Callable[[str, Sequence[str]], List[float]]] = None,
                 model: str = 'scripted') -> None:
        """Load the rules from `path` and/or the keyword arguments."""
        spec: Dict[str, Any] = {}
        if path:
            loaded = _read_structured(path)
            if not isinstance(loaded, Mapping):
                raise LLMConfigError(f'the reply file {path} must hold a mapping with '
                                     "'rules', 'prompts' and/or 'default'.")
            spec = dict(loaded)
        where = path or 'scripted rules'
        rule_specs = list(spec.get('rules') or []) + list(rules or [])
        self._rules = [_Rule(r, f'{where}: rule {i}') for i, r in enumerate(rule_specs)]
        self._prompts = dict(spec.get('prompts') or {})
        self._prompts.update(prompts or {})
        self._default = default if default is not None else spec.get('default')
        self._reply_fn = reply_fn
        self._scores = scores
        self.model = model if not path else os.path.basename(path)
        self.calls: List[Tuple[str, Optional[Sequence[str]], int, float]] = []
        self._lock = threading.Lock()

    def generate(self, prompt: str, stop: Optional[Sequence[str]] = None,
                 max_tokens: int = 256, temperature: float = 0.0) -> str:
        """Return the canned reply for `prompt`, cut at the first stop sequence."""
        with self._lock:
            self.calls.append((prompt, stop, max_tokens, temperature))
            reply = self._lookup(prompt)
        return truncate_at_stop(reply, stop)

    def _lookup(self, prompt: str) -> str:
        if prompt in self._prompts:
            return str(self._prompts[prompt])
        if self._reply_fn is not None:
            reply = self._reply_fn(prompt)
            if reply is not None:
                return reply
        for rule in self._rules:
            if rule.matches(prompt):
                return rule.next_reply()
        if self._default is not None:
            return str(self._default)
        raise NoRecordedReplyError(
            f'the scripted backend has no reply for prompt {prompt_digest(prompt)} '
            f'(ending {prompt[-60:]!r}).')

    def score(self, prompt: str, continuations: Sequence[str]) -> List[float]:
        """Return scores from the `scores` function (0.0 each without one)."""
        if self._scores is None:
            return [0.0] * len(continuations)
        return list(self._scores(prompt, continuations))


@dataclass
class ReplayOptions(BackendOptions):
    """Settings of the replay backend: exact-prompt replay of recorded replies."""

    scripted_file: str = setting('', 'Recorded replies (JSON prompt -> reply; "" = '
                                 "TidyBot's recorded davinci replies).")

    @classmethod
    def create(cls, **kwargs: Any) -> 'ReplayLLM':
        """Build a `ReplayLLM`."""
        return ReplayLLM(**kwargs)

    def kwargs(self) -> Dict[str, Any]:
        """Return the constructor keywords: the recordings file, if one is set."""
        return {'path': self.scripted_file} if self.scripted_file else {}


class ReplayLLM:
    """Look prompts up, exactly, in a recorded file of prompt/completion pairs.

    The file is a JSON list of {prompt, completion[, model]} records (the format of
    TidyBot's recorded davinci replies), or a JSON/YAML mapping prompt -> completion.
    """

    name = 'replay'

    def __init__(self, path: Optional[str] = None, model: Optional[str] = None,
                 strip_trailing: bool = True) -> None:
        """Load the recorded replies (default: TidyBot's davinci completions)."""
        if path is None:
            from planner_pkg.core.data import dataset_path
            path = dataset_path('davinci')
        if not os.path.isfile(path):
            raise LLMConfigError(f'the replay file {path} does not exist.')
        loaded = _read_structured(path)
        self.path = path
        self._replies: Dict[str, str] = {}
        models = set()
        if isinstance(loaded, Mapping):
            self._replies = {str(k): str(v) for k, v in loaded.items()}
        elif isinstance(loaded, list):
            for i, record in enumerate(loaded):
                if not isinstance(record, Mapping) or 'prompt' not in record \
                        or 'completion' not in record:
                    raise LLMConfigError(f'{path}: record {i} needs prompt and completion.')
                self._replies.setdefault(record['prompt'], record['completion'] or '')
                if record.get('model'):
                    models.add(record['model'])
        else:
            raise LLMConfigError(f'{path}: expected a list of records or a mapping.')
        self._stripped = ({k.rstrip(): v for k, v in self._replies.items()}
                          if strip_trailing else {})
        self.model = model or (models.pop() if len(models) == 1 else os.path.basename(path))
        self.misses = 0

    def __len__(self) -> int:
        """Return how many prompts are recorded."""
        return len(self._replies)

    def __contains__(self, prompt: object) -> bool:
        """Return True when `prompt` has a recorded reply."""
        return isinstance(prompt, str) and (prompt in self._replies
                                            or prompt.rstrip() in self._stripped)

    def generate(self, prompt: str, stop: Optional[Sequence[str]] = None,
                 max_tokens: int = 256, temperature: float = 0.0) -> str:
        """Return the recorded reply to `prompt` (cut at the first stop sequence)."""
        reply = self._replies.get(prompt)
        if reply is None:
            reply = self._stripped.get(prompt.rstrip())
        if reply is None:
            self.misses += 1
            raise NoRecordedReplyError(
                f'{os.path.basename(self.path)} has no recorded reply for prompt '
                f'{prompt_digest(prompt)} (ending {prompt[-60:]!r}).')
        return truncate_at_stop(reply, stop)
