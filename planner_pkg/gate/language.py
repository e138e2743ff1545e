"""Which language a request is in, so the gate can refuse the ones its readers do not read.

Two kinds of evidence, both from data rather than word lists of our own:
- the script: text mostly in Han, kana, Hangul, Cyrillic, Arabic, Greek, Devanagari, Hebrew or
  Thai letters is not English, whatever its words;
- the words (Latin script): `wordfreq` knows how common each word is in some 40 languages. A
  word *favours* a language when it is at least `_LEAD` Zipf points more common there than in
  the other. A request is taken for language L only when at least two of its words favour L
  over English and more of its words favour L than favour English. Words English does not know
  either (typos, chat spellings, brand names) are neutral, and the words of the scene and of
  the gate's own vocabulary count as English: a short English request with typos and scene
  names is never taken for another language; a foreign greeting ("hola!") before an English
  request is outvoted by the request.
"""

from __future__ import annotations

from dataclasses import dataclass
import functools
import re
from typing import Dict, FrozenSet, Iterable, List, Optional, Sequence, Tuple
import unicodedata

ENGLISH = 'en'
# Latin-script languages wordfreq has lists for (Serbo-Croatian is 'sh').
_LATIN = ('es', 'fr', 'de', 'it', 'pt', 'nl', 'sv', 'da', 'nb', 'pl', 'cs', 'sk', 'sl', 'sh',
          'ro', 'ca', 'tr', 'fi', 'hu', 'id', 'vi')
# Unicode letter-name prefixes of the scripts that are never English, and the languages
# wordfreq can tell apart within each (the first is the default).
_SCRIPTS: Dict[str, Tuple[str, ...]] = {
    'CJK': ('zh',), 'HIRAGANA': ('ja',), 'KATAKANA': ('ja',), 'HANGUL': ('ko',),
    'CYRILLIC': ('ru', 'uk', 'bg', 'mk'), 'ARABIC': ('ar', 'fa', 'ur'), 'GREEK': ('el',),
    'DEVANAGARI': ('hi',), 'HEBREW': ('he',), 'THAI': ('th',), 'BENGALI': ('bn',),
    'TAMIL': ('ta',),
}
NAMES = {
    'en': 'English', 'es': 'Spanish', 'fr': 'French', 'de': 'German', 'it': 'Italian',
    'pt': 'Portuguese', 'nl': 'Dutch', 'sv': 'Swedish', 'da': 'Danish', 'nb': 'Norwegian',
    'pl': 'Polish', 'cs': 'Czech', 'sk': 'Slovak', 'sl': 'Slovenian', 'sh': 'Serbo-Croatian',
    'ro': 'Romanian', 'ca': 'Catalan', 'tr': 'Turkish', 'fi': 'Finnish', 'hu': 'Hungarian',
    'id': 'Indonesian', 'vi': 'Vietnamese', 'zh': 'Chinese', 'ja': 'Japanese', 'ko': 'Korean',
    'ru': 'Russian', 'uk': 'Ukrainian', 'bg': 'Bulgarian', 'mk': 'Macedonian', 'ar': 'Arabic',
    'fa': 'Persian', 'ur': 'Urdu', 'el': 'Greek', 'hi': 'Hindi', 'he': 'Hebrew', 'th': 'Thai',
    'bn': 'Bengali', 'ta': 'Tamil',
}
_LEAD = 1.0          # Zipf points a word must be more common in one language than the other
_MIN_FOREIGN = 2     # words that must favour the other language
_KNOWN_ZIPF = 6.0    # what a scene or vocabulary word counts for in English
_WORD_RE = re.compile(r"[^\W\d_]+(?:'[^\W\d_]+)?")


@dataclass(frozen=True)
class LanguageGuess:
    """The language a text reads as, and the evidence."""

    code: str                 # ISO 639-1 ('en' when English or undecided)
    by: str                   # 'script', 'words' or '' (English by default)
    foreign_words: Tuple[str, ...] = ()

    @property
    def name(self) -> str:
        """Return the language's English name."""
        return NAMES.get(self.code, self.code)

    @property
    def english(self) -> bool:
        """Return True when the text reads as English."""
        return self.code == ENGLISH


@functools.lru_cache(maxsize=65536)
def _zipf(word: str, lang: str) -> float:
    from wordfreq import zipf_frequency

    return zipf_frequency(word, lang)


@functools.lru_cache(maxsize=256)
def _words_of(phrases: Tuple[str, ...]) -> FrozenSet[str]:
    return frozenset(w.lower() for phrase in phrases for w in _WORD_RE.findall(phrase))


def _script(ch: str) -> str:
    name = unicodedata.name(ch, '')
    for prefix in _SCRIPTS:
        if name.startswith(prefix):
            return prefix
    return 'LATIN' if name.startswith('LATIN') else ''


def _by_script(text: str) -> Optional[str]:
    """Return the non-Latin script most letters are in, or None when most are Latin."""
    counts: Dict[str, int] = {}
    for ch in text:
        if ch.isalpha():
            script = _script(ch)
            counts[script] = counts.get(script, 0) + 1
    total = sum(counts.values())
    foreign = {s: n for s, n in counts.items() if s in _SCRIPTS}
    if not total or 2 * sum(foreign.values()) < total:
        return None
    if 'HIRAGANA' in foreign or 'KATAKANA' in foreign:
        return 'HIRAGANA'   # Japanese mixes kana with Han
    return max(foreign, key=foreign.get)


def _favoured(words: Sequence[str], lang: str, known: FrozenSet[str]
              ) -> Tuple[List[str], int, float]:
    """Return the words favouring `lang` over English, the count favouring English, the lead."""
    theirs: List[str] = []
    ours = 0
    lead = 0.0
    for word in words:
        en = _KNOWN_ZIPF if word in known else _zipf(word, ENGLISH)
        other = _zipf(word, lang)
        lead += other - en
        if other - en >= _LEAD:
            theirs.append(word)
        elif en - other >= _LEAD:
            ours += 1
    return theirs, ours, lead


def _best_of(words: Sequence[str], langs: Iterable[str], known: FrozenSet[str]
             ) -> Tuple[str, List[str], int, float]:
    scored = [(lang,) + _favoured(words, lang, known) for lang in langs]
    return max(scored, key=lambda s: (len(s[1]) - s[2], s[3]))


def guess_language(text: str, known: Iterable[str] = ()) -> LanguageGuess:
    """Return the language `text` reads as; `known` words (the scene's, ...) count as English."""
    words = [w.lower() for w in _WORD_RE.findall(text)]
    known_set = _words_of(tuple(known))
    script = _by_script(text)
    if script is not None:
        langs = _SCRIPTS[script]
        code = langs[0] if len(langs) == 1 else _best_of(words, langs, frozenset())[0]
        return LanguageGuess(code, 'script')
    if not words:
        return LanguageGuess(ENGLISH, '')
    lang, theirs, ours, _ = _best_of(words, _LATIN, known_set)
    if len(theirs) >= _MIN_FOREIGN and len(theirs) > ours:
        return LanguageGuess(lang, 'words', tuple(theirs))
    return LanguageGuess(ENGLISH, '')


def warm_up() -> None:
    """Load every word list once (a few seconds), so no request pays for it."""
    for lang in (ENGLISH,) + _LATIN:
        _zipf('the', lang)
