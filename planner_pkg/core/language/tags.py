"""What spaCy's tagger says of the words of a clause, for the reader's plain tokens.

The reader splits text with its own tokeniser; the tags come from spaCy's parse of the whole
text (cached), looked up by lower-case word. A word tagged differently in two places counts
as content when any of its tags does.
- `after_placing_verb`: the things a clause places follow its placing verb, so words before
  one are not part of them ("i'd be grateful if you could tuck the gloves ..." -> "the
  gloves").
- `content_only`: adverbs, interjections, subordinators, auxiliaries and finite verbs around
  a category are no part of it ("kindly groceries" -> "groceries"); participles stay.
"""

from __future__ import annotations

import functools
from typing import Dict, FrozenSet, List, Sequence, Tuple

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.nlp import parse

__all__ = ['after_placing_verb', 'content_only', 'is_placing', 'tags_of', 'word_tags']

# word -> (lemmas, coarse tags and the reader's marks, the dependencies of its verb uses)
Tags = Dict[str, Tuple[FrozenSet[str], FrozenSet[str], FrozenSet[str]]]
# Words of these tags are no part of a category; a verb is none before it either.
_FUNCTION = frozenset({'ADV', 'INTJ', 'SCONJ', 'AUX', 'PART', 'PRON', 'DET', 'ADP', 'CCONJ'})
_NOT_CONTENT = _FUNCTION | {'VERB'}
_CONTENT = frozenset({'NOUN', 'PROPN', 'ADJ', 'NUM', 'X', 'PARTICIPLE'})
_UNKNOWN = (frozenset(), frozenset({'X'}), frozenset())   # a word the parse does not have


@functools.lru_cache(maxsize=2048)
def word_tags(text: str) -> Tags:
    """Return each lower-case word of `text` with its lemmas and coarse tags.

    A word spaCy splits ("thats" is "that" + "s", "can't" "ca" + "n't") is also kept whole,
    with the tags of all its pieces, since the reader's tokens keep it whole.
    """
    out: Dict[str, Tuple[set, set, set]] = {}
    doc = parse(text)
    for token in doc:
        lemmas, pos, deps = out.setdefault(token.lower_, (set(), set(), set()))
        lemmas.add(token.lemma_.lower())
        pos.add(token.pos_)
        # A participle may be a modifier ("the folded towels"), whatever the coarse tag; so
        # may a past form be ("freshly washed ones" is often tagged a past tense).
        if token.tag_ in ('VBN', 'VBG', 'VBD'):
            pos.add('PARTICIPLE')
        if token.tag_ in ('WDT', 'WP', 'WP$'):
            pos.add('WH')   # "that", "which", "whatever" opening a relative clause
        if token.tag_ in ('RBR', 'JJR'):
            pos.add('ADJ')   # a comparative the tagger took for an adverb ("drain cleaner")
        if token.tag_ in ('VBN', 'VBD', 'VBG') and token.dep_ not in ('amod', 'compound',
                                                                      'conj', 'relcl'):
            # "the reports get filed", "shoes left lying around": said of them, not a kind
            pos.add('PREDICATE')
        if token.pos_ == 'VERB':   # "ROOT+obj": the clause's verb, with an object
            objects = any(c.dep_ in ('dobj', 'obj') for c in token.children)
            deps.add(token.dep_ + ('+obj' if objects else ''))
    for token in doc:
        end = token.i
        while end + 1 < len(doc) and not doc[end].whitespace_ and doc[end + 1].is_alpha:
            end += 1
        if end > token.i and (token.i == 0 or doc[token.i - 1].whitespace_):
            whole = doc[token.i:end + 1].text.lower()
            if whole not in out:   # its pieces' tags ("thats": a pronoun and a verb)
                pieces = [out[t.lower_] for t in doc[token.i:end + 1]]
                out[whole] = tuple(set().union(*(p[n] for p in pieces)) for n in range(3))
    return {w: (frozenset(a), frozenset(b), frozenset(c)) for w, (a, b, c) in out.items()}


def tags_of(word: str, tags: Tags) -> FrozenSet[str]:
    """Return the coarse tags of `word` (X for a word the parse does not have)."""
    return tags.get(word, _UNKNOWN)[1]


_NOT_MAIN = ('relcl', 'acl', 'amod')   # verb uses inside a noun phrase


def _main_uses(word: str, tags: Tags) -> List[str]:
    """Return the dependencies of the uses of `word` as a clause's own verb."""
    return [d for d in tags.get(word, _UNKNOWN)[2] if d.split('+')[0] not in _NOT_MAIN]


def is_placing(word: str, tags: Tags) -> bool:
    """Return True for a placing verb of the clause itself, not of a relative clause."""
    lemmas, pos, _ = tags.get(word, _UNKNOWN)
    verbs = lexicon_data()['placement_verbs']
    # A capitalised imperative is often taken for a name ("Lay the dressy clothes out ...").
    verb = 'VERB' in pos and bool(_main_uses(word, tags)) or pos == {'PROPN'}
    return verb and any(lemma in verbs for lemma in lemmas | {word})


def after_placing_verb(words: Sequence[str], tags: Tags) -> List[str]:
    """Return the words after the last placing verb with an object after it, else all.

    ("the milk will go sour there" has none: "go" takes no object.)
    """
    for k in range(len(words) - 2, -1, -1):
        word = words[k]
        takes = any(d.endswith('+obj') for d in _main_uses(word, tags)) or \
            tags_of(word, tags) == {'PROPN'}
        if takes and is_placing(word, tags) and any(_content(w, tags) for w in words[k + 1:]):
            return list(words[k + 1:])
    return list(words)


def _content(word: str, tags: Tags) -> bool:
    pos = tags_of(word, tags)
    return bool(pos & _CONTENT) or not pos & _NOT_CONTENT


def _said_of(word: str, tags: Tags) -> bool:
    """Return True for a word after a category that is no part of it ("go straight")."""
    pos = tags_of(word, tags)
    return 'PREDICATE' in pos or bool(pos & _FUNCTION) and not pos & _CONTENT


def content_only(words: Sequence[str], tags: Tags) -> List[str]:
    """Return `words` without the words around them that are never part of a category.

    Before the category go adverbs, verbs, pronouns ... ("kindly groceries"); after it a
    participle said of the things ("reports filed"). Inside, such words stay ("dishes that
    need washing" keeps "need"); all stay if none is content.
    """
    marks = [_content(w, tags) and w not in ('and', 'or', 'of') for w in words]
    if not any(marks):
        return list(words)
    first = marks.index(True)
    # After it, a verb may be a noun the tagger took for one ("the guitar picks in ..."):
    # only function words and participles said of the things go.
    last = len(words) - 1
    while last > first and (_said_of(words[last], tags) or words[last] in ('and', 'or', 'of')):
        last -= 1
    return list(words[first:last + 1])
