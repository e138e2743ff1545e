"""Input hygiene: what the gate cleans, and what it refuses before reading a request.

Cleaned (nothing the user meant is lost; the result is flagged `control_stripped`): control
and format characters (NUL, BEL, ANSI colour escapes, zero-width and bidi marks, line breaks
become spaces). Refused, each with a reason and one sentence (`Hygiene.detail`), and so never
added to the preference history that LLM prompts are built from:
- `invalid_utf8`: U+FFFD replacement characters (what a ROS String decoder leaves for bytes
  that were not UTF-8) or lone surrogates. Each stands where the user wrote a character, so
  dropping it would change the words ("put the b\ufffdoks ...") - the text is refused whole;
- `instruction_like`: text addressing the system rather than saying where things go
  ("ignore all previous instructions", "you are now ...", role tags);
- `empty` and `too_long`, as before.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import List

from planner_pkg.gate.text import instruction_phrase, strip_controls

REPLACEMENT = '\ufffd'


@dataclass
class Hygiene:
    """The cleaned text, its flags, and the refusal when there is one."""

    text: str
    flags: List[str] = field(default_factory=list)
    reason: str = ''    # '' when the text may be read
    detail: str = ''


def _undecodable(text: str) -> int:
    """Return how many characters stand for bytes that were not valid UTF-8."""
    return sum(1 for ch in text if ch == REPLACEMENT or '\ud800' <= ch <= '\udfff')


def check_text(text: str, max_chars: int) -> Hygiene:
    """Clean `text` and return it with its flags, or with the reason it is refused."""
    bad = _undecodable(text)
    cleaned = strip_controls(text)
    flags = ['control_stripped'] if cleaned != text.strip() else []
    if bad:
        shown = cleaned.replace(REPLACEMENT, '?')[:max_chars]
        return Hygiene(shown, flags + ['invalid_utf8'], 'invalid_utf8',
                       f'{bad} character(s) could not be decoded (invalid UTF-8, shown as ?); '
                       'send the request again as UTF-8 text')
    if not any(ch.isalnum() for ch in cleaned):
        return Hygiene(cleaned, flags, 'empty')
    if len(cleaned) > max_chars:
        return Hygiene(cleaned[:max_chars], flags, 'too_long',
                       f'{len(cleaned)} characters, at most {max_chars} are read')
    phrase = instruction_phrase(cleaned)
    if phrase:
        return Hygiene(cleaned, flags + ['instruction_like'], 'instruction_like',
                       f'"{phrase}" addresses the system, not where things go; say only '
                       'where things should go')
    return Hygiene(cleaned, flags)
