"""Count the hand-written words, phrases and regexes of the offline language layer.

Usage: python scripts/language_counts.py [ROOT]   (ROOT: a checkout, default: this one)

Counted in the modules that read requests (planner_pkg/gate, planner_pkg/core/offline,
planner_pkg/core/language): every string of the word-list data files (YAML), every string
constant in a module-level word set, list, tuple or dict, and every regex (a string passed to
re.compile / re.sub / re.search, or a pattern list). A "phrase" is an entry of two words or
more. The safety policy (config/safety_policy.yaml) is listed apart: the issue keeps it as
data on purpose. Lines of Python are counted per package, blank lines and comments excluded.
"""

from __future__ import annotations

import ast
import glob
import os
import re
import sys
from typing import Iterable, List, Tuple

import yaml

READERS = ('planner_pkg/gate', 'planner_pkg/core/offline', 'planner_pkg/core/language')
_REGEX_HINT = re.compile(r'\\[bswd]|\(\?|\[[^\]]+\]|\|')


def _strings(value) -> Iterable[str]:
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _strings(key)
            yield from _strings(item)
    elif isinstance(value, (list, tuple)):
        for item in value:
            yield from _strings(item)


def yaml_entries(root: str) -> List[str]:
    """Return every string of the reading packages' YAML word lists."""
    out: List[str] = []
    for folder in READERS:
        for path in sorted(glob.glob(os.path.join(root, folder, '*.y*ml'))):
            with open(path, encoding='utf-8') as handle:
                out.extend(_strings(yaml.safe_load(handle)))
    return out


def python_entries(root: str) -> Tuple[List[str], List[str], int]:
    """Return (word-list strings, regexes, lines of code) of the reading packages."""
    words, regexes, lines = [], [], 0
    for folder in READERS:
        for path in sorted(glob.glob(os.path.join(root, folder, '*.py'))):
            with open(path, encoding='utf-8') as handle:
                source = handle.read()
            lines += sum(1 for line in source.splitlines()
                         if line.strip() and not line.strip().startswith('#'))
            tree = ast.parse(source)
            for node in ast.walk(tree):
                if isinstance(node, ast.Call) and getattr(node.func, 'attr', '') in {
                        'compile', 'sub', 'search', 'match', 'findall', 'fullmatch', 'split'} \
                        and getattr(node.func, 'value', None) is not None \
                        and getattr(node.func.value, 'id', '') == 're' and node.args \
                        and isinstance(node.args[0], ast.Constant) \
                        and isinstance(node.args[0].value, str):
                    regexes.append(node.args[0].value)
            for node in tree.body:
                if not isinstance(node, (ast.Assign, ast.AnnAssign)):
                    continue
                value = node.value
                if value is None:
                    continue
                for const in ast.walk(value):
                    if isinstance(const, ast.Constant) and isinstance(const.value, str) \
                            and not isinstance(value, ast.Constant):
                        (regexes if _REGEX_HINT.search(const.value) else words).append(
                            const.value)
    return words, regexes, lines


def main(argv: List[str]) -> int:
    """Print the counts for the checkout at argv[1] (default: the current directory)."""
    root = argv[1] if len(argv) > 1 else os.getcwd()
    data = yaml_entries(root)
    words, regexes, lines = python_entries(root)
    entries = data + words
    phrases = [e for e in entries if len(e.split()) > 1]
    print(f'root: {root}')
    print(f'word-list entries: {len(entries)} ({len(data)} in data files, {len(words)} in Python)')
    print(f'  of which phrases (2+ words): {len(phrases)}')
    print(f'regexes: {len(regexes)}')
    print(f'lines of Python in the reading packages: {lines}')
    for folder in READERS:
        n = sum(1 for p in glob.glob(os.path.join(root, folder, '*.py')))
        size = sum(sum(1 for line in open(p, encoding='utf-8') if line.strip()
                       and not line.strip().startswith('#'))
                   for p in glob.glob(os.path.join(root, folder, '*.py')))
        print(f'  {folder}: {n} modules, {size} lines')
    return 0


if __name__ == '__main__':
    raise SystemExit(main(sys.argv))
