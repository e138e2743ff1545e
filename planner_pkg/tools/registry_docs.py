"""Print the README's tables of backends and strategies from their registries.

    python -m planner_pkg.tools.registry_docs

The README carries this output verbatim between `<!-- registry:... -->` markers, and
`test/test_registry_docs.py` fails when the two drift apart: after adding a backend or a
strategy, run this and paste.
"""

from __future__ import annotations

from typing import List

from planner_pkg.core.backends import AUTO, BACKENDS, settings
from planner_pkg.core.prompts import strategies, strategy_template


def backends_table() -> List[str]:
    """Return the markdown lines of the backend table."""
    lines = ['| backend | what | needs |', '|---|---|---|']
    lines += [f'| `{b.name}` | {b.summary} | {b.needs} |' for b in BACKENDS.values()]
    lines.append(f'| `{AUTO}` | `gemini` when GEMINI_API_KEY or GOOGLE_API_KEY is set, else '
                 '`embedding`; the node logs which | |')
    return lines


def settings_table() -> List[str]:
    """Return the markdown lines of the backend settings (node parameters and CLI flags)."""
    lines = ['| parameter (`--flag`) | backends | meaning |', '|---|---|---|']
    for s in settings():
        flag = '--' + s.name.replace('_', '-')
        lines.append(f'| `{s.name}` (`{flag}`) | {", ".join(s.backends)} | {s.help} |')
    return lines


def strategies_table() -> List[str]:
    """Return the markdown lines of the strategy table (from the prompt front matter)."""
    lines = ['| strategy | what | samples | can score |', '|---|---|---:|---|']
    for name in strategies():
        template = strategy_template(name)
        description = str(template.meta.get('description', '')).rstrip('.')
        lines.append(f'| `{name}` | {description} | {template.samples or 1} | '
                     f'{"yes" if template.scoring else ""} |')
    return lines


def blocks() -> dict:
    """Return marker name -> the text the README holds between its markers."""
    return {'backends': '\n'.join(backends_table()), 'settings': '\n'.join(settings_table()),
            'strategies': '\n'.join(strategies_table())}


def main() -> None:
    """Print each block with its README markers."""
    for name, text in blocks().items():
        print(f'<!-- registry:{name} -->\n{text}\n<!-- /registry:{name} -->\n')


if __name__ == '__main__':
    main()
