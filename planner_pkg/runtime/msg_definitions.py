"""Message definitions in the `ros2msg` form MCAP and Foxglove read, from installed .msg files.

A rosbag2 MCAP file embeds, per type, the type's own `.msg` text followed by the text of every
type it uses, each after a line of 80 `=` and a `MSG: pkg/msg/Type` line (the form rosbag2's
`LocalMessageDefinitionSource` writes). The texts come from `share/<pkg>/msg/<Type>.msg` of the
installed packages, found through the ament index, so a project's own messages (planner_msgs)
and ones no library knows built in (tf2_msgs) are described as well as std_msgs. The type's
RIHS01 hash comes from the `.json` type description rosidl installs next to the `.msg`.
"""

from __future__ import annotations

from dataclasses import dataclass
import json
import os
import re
from typing import Callable, Dict, List, Optional

__all__ = ['Definition', 'DefinitionError', 'DefinitionSource', 'SEPARATOR',
           'dependencies_of', 'share_directory']

SEPARATOR = '=' * 80
PRIMITIVES = frozenset({
    'bool', 'byte', 'char', 'float32', 'float64', 'int8', 'uint8', 'int16', 'uint16', 'int32',
    'uint32', 'int64', 'uint64', 'string', 'wstring', 'time', 'duration'})
_FIELD_TYPE = re.compile(r'^\s*([A-Za-z][\w/]*)')


class DefinitionError(LookupError):
    """No installed .msg file describes a type."""


@dataclass(frozen=True)
class Definition:
    """One type's embedded definition: `ros2msg` text and its RIHS01 hash ('' if unknown)."""

    msgtype: str
    text: str
    type_hash: str


def share_directory(package: str) -> str:
    """Return the installed share folder of `package` (ament index); raise DefinitionError."""
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    except ImportError as exc:
        raise DefinitionError(f'no ament index to find package {package!r}') from exc
    try:
        return get_package_share_directory(package)
    except (PackageNotFoundError, ValueError, LookupError) as exc:
        raise DefinitionError(f'package {package!r} is not installed') from exc


def _split(msgtype: str) -> tuple:
    parts = msgtype.split('/')
    if len(parts) == 2:
        parts = [parts[0], 'msg', parts[1]]
    if len(parts) != 3 or not all(parts):
        raise DefinitionError(f'not a message type name: {msgtype!r} (want pkg/msg/Type)')
    return tuple(parts)


def dependencies_of(text: str, package: str) -> List[str]:
    """Return the `pkg/msg/Type` names of the non-primitive field types in a .msg text."""
    found: List[str] = []
    for line in text.splitlines():
        line = line.split('#', 1)[0].strip()
        match = _FIELD_TYPE.match(line)
        if not match:
            continue
        base = match.group(1)
        if base in PRIMITIVES:
            continue
        if '/' in base:
            pkg, name = base.split('/')[0], base.split('/')[-1]
        elif base == 'Header':
            pkg, name = 'std_msgs', 'Header'
        else:
            pkg, name = package, base
        full = f'{pkg}/msg/{name}'
        if full not in found:
            found.append(full)
    return found


class DefinitionSource:
    """Build and cache `ros2msg` definitions; `find_share(pkg)` locates a package's share."""

    def __init__(self, find_share: Callable[[str], str] = share_directory) -> None:
        self._find_share = find_share
        self._texts: Dict[str, str] = {}
        self._cache: Dict[str, Definition] = {}

    def _text(self, msgtype: str) -> str:
        if msgtype not in self._texts:
            pkg, kind, name = _split(msgtype)
            path = os.path.join(self._find_share(pkg), kind, f'{name}.msg')
            try:
                with open(path, encoding='utf-8') as handle:
                    self._texts[msgtype] = handle.read()
            except OSError as exc:
                raise DefinitionError(f'no definition of {msgtype} ({path}: '
                                      f'{exc.strerror})') from exc
        return self._texts[msgtype]

    def _hash(self, msgtype: str) -> str:
        pkg, kind, name = _split(msgtype)
        path = os.path.join(self._find_share(pkg), kind, f'{name}.json')
        try:
            with open(path, encoding='utf-8') as handle:
                hashes = json.load(handle).get('type_hashes', [])
        except (OSError, ValueError):
            return ''
        return next((h.get('hash_string', '') for h in hashes
                     if h.get('type_name') == msgtype), '')

    def get(self, msgtype: str) -> Definition:
        """Return the definition of `msgtype` with all its dependencies; raise DefinitionError."""
        if msgtype in self._cache:
            return self._cache[msgtype]
        pkg, kind, name = _split(msgtype)
        full = f'{pkg}/{kind}/{name}'
        blocks = [self._text(full).rstrip('\n')]
        seen = {full}
        queue = dependencies_of(blocks[0], pkg)
        while queue:
            dep = queue.pop(0)
            if dep in seen:
                continue
            seen.add(dep)
            text = self._text(dep).rstrip('\n')
            blocks.append(f'{SEPARATOR}\nMSG: {dep}\n{text}')
            queue += [d for d in dependencies_of(text, dep.split('/')[0]) if d not in seen]
        definition = Definition(full, '\n'.join(blocks) + '\n', self._hash(full))
        self._cache[msgtype] = definition
        return definition

    def find(self, msgtype: str) -> Optional[Definition]:
        """Return the definition of `msgtype`, or None when it cannot be built."""
        try:
            return self.get(msgtype)
        except DefinitionError:
            return None
