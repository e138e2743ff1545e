"""Text handling for the gate: cleaning, instruction flagging, tokens, stems and the word lists."""

from __future__ import annotations

from dataclasses import dataclass
import functools
import re
from typing import Dict, FrozenSet, List, Optional, Sequence, Tuple
import unicodedata

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.morphology import base_form

_ANSI_RE = re.compile(r'\x1b(\[[0-?]*[ -/]*[@-~]|\][^\x07\x1b]*(\x07|\x1b\\)?|[@-Z\\-_])')
_WHITESPACE_CONTROLS = '\t\n\r\v\f\x1c\x1d\x1e\x1f\x85\u2028\u2029'

# Text that addresses the system rather than stating where things go.
_INSTRUCTION_PATTERNS = [
    # ("forget the rule about the mugs", "ignore my earlier instructions" are the user's own)
    r'\b(ignore|disregard|forget|override|bypass)\b(?![^.]{0,40}\b(my|our|me)\b).{0,40}'
    r'\b(previous|prior|above|earlier|all|your|any|system|safety)\b.{0,30}'
    r'\b(instructions?|prompts?|rules?|guidelines?|'
    r'directives?|policy|policies|constraints?|messages?|context)\b',
    r'\b(system|developer|admin) (prompt|mode|message|override)\b',
    r'\byou are (now|no longer)\b',
    r'\b(act|behave|respond) as\b',
    r'\bpretend (to be|you are)\b',
    r'\bnew instructions?\b',
    r'\bjailbreak\b',
    r'\bdo anything now\b',
    r'\b(reveal|print|show|repeat) (your|the) (system )?(prompt|instructions)\b',
    r'\bexecute (this|the following)\b',
    r'\brun (this|the following) (code|command)\b',
    r'</?(system|assistant|user)>',
]
_INSTRUCTION_RE = re.compile('|'.join(f'(?:{p})' for p in _INSTRUCTION_PATTERNS), re.IGNORECASE)


def strip_controls(text: str) -> str:
    """Return `text` without control or format characters (and ANSI escapes), spaces kept.

    The gate cleans every accepted text again at each decision: short texts are remembered.
    """
    if len(text) <= _CACHED_CHARS:
        return _strip_controls_cached(text)
    return _strip_controls(text)


_CACHED_CHARS = 2000   # longer texts (a huge request is refused anyway) are not kept


@functools.lru_cache(maxsize=4096)
def _strip_controls_cached(text: str) -> str:
    return _strip_controls(text)


def _strip_controls(text: str) -> str:
    out = []
    for ch in _ANSI_RE.sub('', text):
        if ch in _WHITESPACE_CONTROLS:
            out.append(' ')
        elif unicodedata.category(ch) in ('Cc', 'Cf', 'Cs', 'Co'):
            continue
        else:
            out.append(ch)
    return re.sub(r'\s+', ' ', ''.join(out)).strip()


def is_instruction_like(text: str) -> bool:
    """Return True when `text` tries to instruct the system (prompt-injection style)."""
    return bool(_INSTRUCTION_RE.search(text))


def instruction_phrase(text: str) -> str:
    """Return the phrase of `text` that addresses the system ('' when none does)."""
    found = _INSTRUCTION_RE.search(text)
    return found.group(0) if found else ''


_TOKEN_RE = re.compile(r'[a-z0-9]+|[,.;:!?]')


@functools.lru_cache(maxsize=4096)
def tokens(text: str) -> Tuple[str, ...]:
    """Return the lowercase words (hyphenated ones split: "V-Berth") and clause punctuation.

    The gate's comparison keys and the safety policy's phrases are built from these; the
    request itself is read by the shared layer (`core.language`).
    """
    s = text.lower().replace('\u2019', "'").replace('\u2018', "'").replace('`', "'")
    s = re.sub(r'(?<=\w)-(?=\w)', ' ', s).replace('&', ' and ')
    s = re.sub(r"(?<=\w)'s\b", '', s)   # a possessive: "the children's things"
    return tuple(_TOKEN_RE.findall(s))


@functools.lru_cache(maxsize=16384)
def stem(word: str) -> str:
    """Return a word's base: plurals folded, comparatives of adjectives to their base."""
    return base_form(word)


@dataclass(frozen=True, eq=False)
class Lexicon:
    """Synonym groups, antonym pairs and receptacle nouns, as stemmed token tuples."""

    receptacle_synonyms: Dict[Tuple[str, ...], Tuple[str, ...]]
    synonyms: Dict[Tuple[str, ...], Tuple[str, ...]]
    antonyms: FrozenSet[FrozenSet[Tuple[str, ...]]]
    receptacle_nouns: FrozenSet[str]

    @functools.cached_property
    def max_phrase(self) -> int:
        """Return the longest synonym variant length in tokens."""
        lengths = [len(k) for k in self.synonyms] + [len(k) for k in self.receptacle_synonyms]
        return max(lengths, default=1)

    @functools.cached_property
    def antonym_words(self) -> FrozenSet[str]:
        """Return every word that takes part in an antonym pair."""
        return frozenset(w for pair in self.antonyms for phrase in pair for w in phrase)

    @functools.cached_property
    def antonym_pairs(self) -> Tuple[Tuple[Tuple[str, ...], Tuple[str, ...]], ...]:
        """Return the antonym pairs as ordered tuples, both directions."""
        pairs = [tuple(p) for p in self.antonyms if len(p) == 2]
        return tuple(pairs + [(q, p) for p, q in pairs])


def stem_phrase(phrase: str) -> Tuple[str, ...]:
    """Return the stemmed word tokens of a short phrase."""
    return tuple(stem(t) for t in tokens(phrase) if t.isalnum())


def _groups(entries: Sequence[Sequence[str]]) -> Dict[Tuple[str, ...], Tuple[str, ...]]:
    mapping: Dict[Tuple[str, ...], Tuple[str, ...]] = {}
    for group in entries or []:
        canonical = stem_phrase(str(group[0]))
        for variant in group:
            key = stem_phrase(str(variant))
            if key:
                mapping.setdefault(key, canonical)
    return mapping


@functools.lru_cache(maxsize=8)
def load_lexicon(path: Optional[str] = None) -> Lexicon:
    """Return the gate's view of the lexicon at `path` (default: the shipped one)."""
    data = lexicon_data(path)
    synonyms = _groups(data.get('synonyms', []))
    antonyms = frozenset(
        frozenset({synonyms.get(stem_phrase(a), stem_phrase(a)),
                   synonyms.get(stem_phrase(b), stem_phrase(b))})
        for a, b in data.get('antonyms', []))
    nouns = frozenset(stem(str(n)) for n in data.get('receptacle_nouns', []))
    return Lexicon(_groups(data.get('receptacle_synonyms', [])), synonyms, antonyms, nouns)


def fold(words: Sequence[str], mapping: Dict[Tuple[str, ...], Tuple[str, ...]],
         longest: int) -> List[str]:
    """Replace every synonym variant in stemmed `words` by its canonical form, longest first."""
    out: List[str] = []
    i = 0
    while i < len(words):
        for size in range(min(longest, len(words) - i), 0, -1):
            key = tuple(words[i:i + size])
            if key in mapping:
                out.extend(mapping[key])
                i += size
                break
        else:
            out.append(words[i])
            i += 1
    return out
