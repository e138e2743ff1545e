"""A tolerant parser for LLM plans and summaries.

It reads `pick_and_place(object, receptacle)` calls out of whatever the model wrote: prose
around them, comments, code fences, single/curly/back quotes or none, keyword arguments,
several calls on one line, a missing closing parenthesis, and a `Plan:` (or `Fixed Plan:`)
section after the reasoning, which wins over the calls inside the reasoning. It never raises
on odd text; it returns what it could read and notes about what it skipped. Names are not
checked here (see `grounding`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
import re
from typing import List, Optional, Tuple

from planner_pkg.core.types import Placement

_CALL = re.compile(r'pick[_ ]?and[_ ]?place\s*\(', re.I)
_SECTION = re.compile(r'^\s*[#*>\s]*(fixed\s+plan|final\s+plan|plan)\s*[:*]*\s*(.*)$', re.I)
_FENCE = re.compile(r'^\s*(```|~~~)')
_QUOTES = str.maketrans({'\u201c': '"', '\u201d': '"', '\u201e': '"', '\u00ab': '"',
                         '\u00bb': '"', '\u2018': "'", '\u2019': "'", '\u201a': "'"})
_KEYWORD = re.compile(r'^\s*[A-Za-z_]\w*\s*=\s*')
_STRIP = ' \t"\'.;:)'


@dataclass
class ParseResult:
    """What the parser read: the calls in order and notes about what it skipped or fixed."""

    placements: List[Placement] = field(default_factory=list)
    notes: List[Tuple[str, str]] = field(default_factory=list)
    section: str = ''  # 'plan', 'fixed plan' or '' (calls taken from the whole text)

    def note(self, kind: str, detail: str) -> None:
        """Record one note."""
        self.notes.append((kind, detail))


def parse_plan(text: Optional[str], first_object: Optional[str] = None) -> ParseResult:
    """Return the placements written in `text`.

    With `first_object`, `text` is the continuation of a prompt that ended in
    `pick_and_place("<first_object>",`, so its first line carries that object's receptacle.
    """
    result = ParseResult()
    text = (text or '').translate(_QUOTES)
    if first_object is not None:
        text = f'pick_and_place("{first_object}",{text}'
    lines = _clean_lines(text, result)
    start, label = _last_section(lines)
    if start is not None:
        section = _calls(lines[start:], result)
        if section:
            result.section = label
            result.placements = section
            return result
        result.note('empty_section', f'the {label!r} section held no calls; read the whole text')
    result.placements = _calls(lines, result)
    if not result.placements and text.strip():
        result.note('no_calls', 'no pick_and_place call found in the reply')
    return result


def parse_summary(text: Optional[str]) -> str:
    """Return the one-sentence summary in a reply (the first line with words in it)."""
    text = (text or '').translate(_QUOTES)
    for raw in text.splitlines():
        line = raw.strip()
        if not line or _FENCE.match(line):
            continue
        line = re.sub(r'^[#*>\-\s]*(summary\s*:)?\s*', '', line, flags=re.I).strip()
        line = line.strip('"\' ')
        if re.search(r'\w', line):
            return line
    return ''


def _clean_lines(text: str, result: ParseResult) -> List[str]:
    """Drop code fences and comment lines; cut trailing comments after a call."""
    lines = []
    for raw in text.splitlines():
        if _FENCE.match(raw):
            result.note('fence', 'code fence removed')
            continue
        stripped = raw.strip()
        if stripped.startswith(('#', '//')) and not _SECTION.match(stripped.lstrip('#/ ')):
            if _CALL.search(stripped):
                result.note('comment', f'commented-out call ignored: {stripped[:60]}')
            continue
        lines.append(raw)
    return lines


def _last_section(lines: List[str]) -> Tuple[Optional[int], str]:
    """Return where the last `Plan:` / `Fixed Plan:` header is (the line index) and its label."""
    found: Tuple[Optional[int], str] = (None, '')
    for i, line in enumerate(lines):
        match = _SECTION.match(line)
        if match and (not match.group(2) or _CALL.search(match.group(2))):
            found = (i, ' '.join(match.group(1).lower().split()))
    return found


def _calls(lines: List[str], result: ParseResult) -> List[Placement]:
    out: List[Placement] = []
    for line in lines:
        starts = [m.end() for m in _CALL.finditer(line)]
        for k, begin in enumerate(starts):
            end = starts[k + 1] if k + 1 < len(starts) else len(line)
            chunk = line[begin:end]
            close = _closing_paren(chunk)
            if close is None:
                result.note('unclosed', f'call without a closing parenthesis: {chunk[:60]}')
                args = chunk
            else:
                args = chunk[:close]
                if re.search(r'#|//', chunk[close:]):
                    result.note('comment', f'trailing comment ignored: {chunk[close:][:60]}')
            pair = _split_args(args)
            if pair is None:
                result.note('unparsable', f'cannot read the arguments of: {args[:60]}')
                continue
            out.append(Placement(*pair))
    return out


def _closing_paren(chunk: str) -> Optional[int]:
    """Return the index of the parenthesis that closes the call, skipping quoted text."""
    quote = None
    depth = 0
    for i, ch in enumerate(chunk):
        if quote:
            if ch == quote and not _inner_apostrophe(chunk, i, quote):
                quote = None
        elif ch in '"\'' and not _inner_apostrophe(chunk, i, ch):
            quote = ch
        elif ch == '(':
            depth += 1
        elif ch == ')':
            if depth == 0:
                return i
            depth -= 1
    return None


def _inner_apostrophe(text: str, i: int, quote: str) -> bool:
    """Return True for an apostrophe between two letters (men's), which is not a quote."""
    return (quote == "'" and 0 < i < len(text) - 1 and text[i - 1].isalnum()
            and text[i + 1].isalnum())


def _split_args(args: str) -> Optional[Tuple[str, str]]:
    """Return (object, receptacle) from the text between the parentheses."""
    args = args.strip().replace('`', "'")
    for pattern in (r'^"(.*?)"\s*,\s*"(.*?)"', r"^'(.*?)'\s*,\s*'(.*?)'\s*$",
                    r"^'(.*?)'\s*,\s*'(.*?)'", r'^["\']?(.*?)["\']?\s*,\s*(.*)$'):
        match = re.match(pattern, _strip_keywords(args), re.S)
        if match:
            obj, rec = (_tidy(match.group(1)), _tidy(match.group(2)))
            if obj and rec:
                return obj, rec
    return None


def _strip_keywords(args: str) -> str:
    """Turn `object="a", receptacle="b"` into `"a", "b"`."""
    parts = re.split(r',(?=\s*[A-Za-z_]\w*\s*=)', args)
    if len(parts) == 2 and all(_KEYWORD.match(p) for p in parts):
        return ','.join(_KEYWORD.sub('', p, count=1) for p in parts)
    return args


def _tidy(name: str) -> str:
    name = name.strip().strip(_STRIP).strip()
    return ' '.join(name.split())
