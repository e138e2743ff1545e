"""The speech and chat front end: a request as people say or type it -> a plain request.

Speech recognisers give lower-case text without punctuation, with fillers, repeated words,
self-corrections and number words; people who type send typos, abbreviations, tag questions,
telegraphic lists and chit-chat around the one sentence that asks for something. Every reader
of requests (the gate, the offline planner) reads the output of `normalize`, so they see the
same plain request. `Normalized.rewrites` says what was rewritten and why, for the gate's
flags and the plan's diagnostics.

The words live in the lexicon (`lexicon.yaml`); the mechanisms here use spaCy's tags and sentences
(`nlp.parse`), `rapidfuzz` and `wordfreq` (`spelling`). Clean written text comes back as it
was: a rewrite is applied only where its trigger is present.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import functools
import re
from typing import Any, Dict, List, Optional, Sequence, Tuple

from planner_pkg.core.language import spelling
from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.nlp import parse
from planner_pkg.core.language.scene_names import scene_synonyms

__all__ = ['Normalized', 'normalize', 'Rewrite']

_EMOTICON = re.compile(r'(?<!\w)(?:[:;=]-?[()dDpP/\\|]+|<3|\^\^)(?!\w)')
# Emoji and pictographs (the emoji blocks, misc symbols and dingbats, misc technical such as
# the clocks, and the stars and squares of misc symbols and arrows); not the arrows of U+2190
# ("dishes → sink" is a placement).
_SYMBOL = re.compile('[\U0001F000-\U0001FAFF\u2600-\u27BF\u2300-\u23FF\u2B00-\u2BFF'
                     '\uFE0F\u200D]')
_TOKEN = re.compile(r"->|[A-Za-z0-9]+(?:'[A-Za-z]+)*|[^\sA-Za-z0-9]")
# Arrows people type for a placement ("dishes → sink", "mugs ➡️ shelf"): read as "->".
_ARROW = re.compile('\\s*(?:[\u2192\u21D2\u27F6\u2794\u279C-\u279E\u27A1]|=>)\uFE0F?\\s*')
_WORD_SETS = ('to_before', 'reactions', 'hesitations', 'clause_openers', 'placement_verbs',
              'receiving_verbs', 'place_nouns', 'aside_openers', 'target_prepositions',
              'social_words', 'receptacle_nouns', 'place_modifiers', 'scope_words',
              'topic_shifts', 'one_letter_words')


@dataclass(frozen=True)
class Rewrite:
    """One rewrite of the front end: its kind, and the words before and after."""

    kind: str
    before: str
    after: str = ''


@dataclass
class Normalized:
    """The plain request, and what the front end changed to get it."""

    text: str
    original: str
    rewrites: List[Rewrite] = field(default_factory=list)

    @property
    def kinds(self) -> List[str]:
        """Return the kinds of rewrite applied, each once, in order."""
        return rewrite_kinds(self.rewrites)


def rewrite_kinds(rewrites: Sequence[Rewrite]) -> List[str]:
    """Return the kinds of `rewrites`, each once, in order."""
    return list(dict.fromkeys(r.kind for r in rewrites))


@functools.lru_cache(maxsize=1)
def words() -> Dict[str, Any]:
    """Return the front end's word lists (sections of the lexicon), as sets where looked up."""
    data = dict(lexicon_data())
    data['marker_tokens'] = sorted((tuple(m.split()) for m in data['repair_markers']),
                                   key=len, reverse=True)
    data['filler_tokens'] = sorted((tuple(m.split()) for m in data['filler_phrases']
                                    + data['discourse_phrases']), key=len, reverse=True)
    data['tag_tokens'] = sorted((tuple(m.replace('?', '').split()) for m in data['tag_words']),
                                key=len, reverse=True)
    for key in _WORD_SETS:  # looked up word by word: sets, built once
        data[key] = frozenset(data[key])
    return data


def normalize(text: str, receptacles: Sequence[str] = (),
              objects: Sequence[str] = ()) -> Normalized:
    """Return the plain request `text` says, given the scene's names (either may be empty)."""
    return _normalize(text, tuple(receptacles), tuple(objects))


@functools.lru_cache(maxsize=4096)
def _normalize(text: str, receptacles: Tuple[str, ...],
               objects: Tuple[str, ...]) -> Normalized:
    out = Normalized(text=text, original=text)
    arrows = _ARROW.sub(' -> ', text)
    if arrows != text:
        out.rewrites.append(Rewrite('abbreviation', 'arrow', '->'))
    cleaned = _SYMBOL.sub(' ', _EMOTICON.sub(' ', _emoji_breaks(arrows)))
    if cleaned != text:
        out.rewrites.append(Rewrite('reaction', 'emoji or emoticon'))
    tokens = _tokens(cleaned)
    vocabulary = spelling.vocabulary_of(receptacles + objects, words()['receptacle_nouns']
                                        | words()['place_modifiers'])
    tokens = _asterisk_repairs(tokens, out)
    for step in (_abbreviations, _reactions, _typos):
        tokens = step(tokens, out, vocabulary)
    tokens = _repetitions(tokens, out)
    tokens = _fillers(tokens, out)
    tokens = _with_parse(_join(tokens), out, receptacles)
    tokens = _scene_names(tokens, out, receptacles)
    out.text = _tidy(_join(tokens)) if out.rewrites else text
    return out


# ------------------------------------------------------------------ plain token steps

Token = List[str]  # [text, trailing whitespace]


def _tokens(text: str) -> List[Token]:
    found = list(_TOKEN.finditer(text))
    return [[m.group(0), text[m.end():found[i + 1].start()] if i + 1 < len(found) else '']
            for i, m in enumerate(found)]


def _join(tokens: Sequence[Token]) -> str:
    return ''.join(t + ws for t, ws in tokens)


def _asterisk_repairs(tokens: List[Token], out: Normalized) -> List[Token]:
    """Read the chat correction "top rack *bottom rack" as "top rack i mean bottom rack".

    A '*' after a space and glued to the word it brings is the typed way to correct what
    came before; the self-repair step then keeps the correction. "2*3" is left alone.
    """
    result = []
    for i, (word, ws) in enumerate(tokens):
        glued = word == '*' and ws == '' and i + 1 < len(tokens) and tokens[i + 1][0].isalpha()
        if glued and i > 0 and tokens[i - 1][1] != '':
            out.rewrites.append(Rewrite('abbreviation', '*', 'i mean'))
            result.append(['i mean', ' '])
        else:
            result.append([word, ws])
    return result


def _abbreviations(tokens: List[Token], out: Normalized, _vocabulary) -> List[Token]:
    table = words()['abbreviations']
    to_before = words()['to_before']
    result = []
    for i, (word, ws) in enumerate(tokens):
        full = table.get(word.lower())
        if word == '2' and i + 1 < len(tokens) and tokens[i + 1][0].lower() in to_before:
            full = 'to'
        full = full or _unstretched(word)
        if full is not None and not (len(word) == 1 and not _between_words(tokens, i)):
            out.rewrites.append(Rewrite('abbreviation', word, full))
            result.append([full, ws or ' '])
        else:
            result.append([word, ws])
    return result


def _unstretched(word: str) -> Optional[str]:
    """Return "so" for "soooo": a run of 3+ letters shrunk to the likelier English word."""
    if not word.isalpha() or not re.search(r'(\w)\1\1', word):
        return None
    shrunk = {re.sub(r'(\w)\1{2,}', r'\1', word.lower()),
              re.sub(r'(\w)\1{2,}', r'\1\1', word.lower())}
    best = max(sorted(shrunk), key=spelling.frequency)
    return best if spelling.known_word(best) else None


def _between_words(tokens: Sequence[Token], i: int) -> bool:
    """Return True when a one-letter word stands between words ("cups n mugs", "can u put").

    Before it may also be a number, a clause break or the start of the message ("shelf 1 n
    fruit", "..., n the bowls", "k? n the cups", "k so the cups ..."); not inside a compound
    ("u-shaped") nor among other letters ("vitamin b and c").
    """
    if not 0 <= i < len(tokens):
        return False
    if i == 0:   # the start of the message opens like a clause break
        tokens, i = [['.', ' ']] + list(tokens), 1
    table = words()['abbreviations']
    before = tokens[i - 1][0]
    after = tokens[i + 1][0] if i + 1 < len(tokens) else ''
    ends = after in ('', '?', '!', '.', ',')   # "... k?", "u r, ..."
    opens = (before.isalpha() and (len(before) > 1 or before.lower() in table)) \
        or before.isdigit() or before in ',;.?!)'
    # after: a word, another one-letter abbreviation ("u r the best") or the end
    closes = ends or (after.isalpha() and (len(after) > 1 or after.lower() in table
                                           or after.lower() in words()['one_letter_words']))
    return opens and closes and tokens[i - 1][1] != '' and (tokens[i][1] != '' or ends)


def _reactions(tokens: List[Token], out: Normalized, _vocabulary) -> List[Token]:
    reactions = words()['reactions']
    kept = [t for t in tokens if t[0].lower() not in reactions]
    if len(kept) != len(tokens):
        out.rewrites.append(Rewrite('reaction', ' '.join(t[0] for t in tokens
                                                         if t[0].lower() in reactions)))
    return kept


def _typos(tokens: List[Token], out: Normalized, vocabulary) -> List[Token]:
    result = []
    for word, ws in tokens:
        fixed = spelling.correct(word, vocabulary)
        if fixed is not None:
            out.rewrites.append(Rewrite('typo', word, fixed))
            word = fixed
        result.append([word, ws])
    return result


def _repetitions(tokens: List[Token], out: Normalized) -> List[Token]:
    """Drop an immediate repeat of one to three words ("the the", "in the in the")."""
    result: List[Token] = []
    for token in tokens:
        result.append(token)
        for size in (3, 2, 1):
            if len(result) >= 2 * size and all(
                    a[0].isalpha() and a[0].lower() == b[0].lower()
                    for a, b in zip(result[-2 * size:-size], result[-size:])):
                repeated = ' '.join(t[0] for t in result[-size:])
                out.rewrites.append(Rewrite('repetition', f'{repeated} {repeated}', repeated))
                result[-size - 1][1] = result[-1][1]  # keep the space after the repeat
                del result[-size:]
                break
    return result


def _fillers(tokens: List[Token], out: Normalized) -> List[Token]:
    fillers = words()['hesitations']
    lowers = [t[0].lower() for t in tokens]
    result: List[Token] = []
    i = 0
    while i < len(tokens):
        phrase = _match_at(lowers, i, words()['filler_tokens'])
        if phrase:
            out.rewrites.append(Rewrite('filler', ' '.join(phrase)))
            i += len(phrase)
        elif tokens[i][0].lower() in fillers:
            out.rewrites.append(Rewrite('filler', tokens[i][0]))
            i += 1
        else:
            result.append(tokens[i])
            i += 1
    return result


def _match_at(lowers: Sequence[str], i: int, phrases: Sequence[Tuple[str, ...]]) -> Tuple:
    """Return the longest phrase that starts at word `i` of the lower-cased `lowers`."""
    for phrase in phrases:
        if tuple(lowers[i:i + len(phrase)]) == phrase:
            return phrase
    return ()


# A reaction between two words of a typed message ends what came before it ("... the chips 🙄
# snacks go ..."): chat uses emoji as punctuation. Not after a word that needs a noun next,
# nor before a sign-off ("... in the basket 🐶 pls thx").
_BETWEEN_WORDS = re.compile(r'(\w+)\s*((?:%s|%s)+)\s+(?=\w)' % (_SYMBOL.pattern,
                                                                _EMOTICON.pattern))


def _emoji_breaks(text: str) -> str:
    needs_noun = words()['to_before'] | words()['target_prepositions']
    social = words()['social_words'] | frozenset(words()['abbreviations'])

    def cut(match: 're.Match[str]') -> str:
        word = match.group(1)
        rest = re.split(r'[.!?\n]', text[match.end():], maxsplit=1)[0]
        sign_off = all(w in social for w in re.findall(r"[\w']+", rest.lower()))
        return match.group(0) if word.lower() in needs_noun or sign_off else f'{word}. '
    return _BETWEEN_WORDS.sub(cut, text)


def _tidy(text: str) -> str:
    text = re.sub(r'\s+([,.!?;:])', r'\1', text)
    text = re.sub(r'([,;:])(\s*[,;:])+', r'\1', text)
    text = re.sub(r'^[\s,.;:!?]+', '', text)
    text = re.sub(r'[\s,;:]+([.!?])', r'\1', text)
    text = re.sub(r'[\s,;:]+$', '', text)
    return re.sub(r'\s{2,}', ' ', text).strip()


def _scene_names(tokens: List[Token], out: Normalized,
                 receptacles: Tuple[str, ...]) -> List[Token]:
    spans = scene_synonyms([t[0].lower() for t in tokens], receptacles)
    for start, end, scene in reversed(spans):
        said = ' '.join(t[0] for t in tokens[start:end])
        out.rewrites.append(Rewrite('scene_name', said, ' '.join(scene)))
        tokens[start:end] = [[w, ' '] for w in scene[:-1]] + [[scene[-1], tokens[end - 1][1]]]
    return tokens


def _with_parse(text: str, out: Normalized, receptacles: Tuple[str, ...]) -> List[Token]:
    from planner_pkg.core.language.spoken import rewrite_parsed

    return _tokens(rewrite_parsed(parse(text), out, receptacles))
