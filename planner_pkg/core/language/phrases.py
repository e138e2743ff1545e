"""The object phrase of a clause: its bounds, what "ones" stands for, negation, lists.

Helpers of `clauses._read_clause`; the tags come from spaCy's parse of the whole text
(`tags.word_tags`).
"""

from __future__ import annotations

from typing import List, Optional, Sequence

from planner_pkg.core.language.categories import leading_attributes
from planner_pkg.core.language.tags import Tags, is_placing, tags_of
from planner_pkg.core.language.vocabulary import load_vocabulary
from planner_pkg.core.language.words import (
    DETERMINERS,
    MODALS,
    NEGATIONS,
    PRO_FORMS,
    content_words,
)

__all__ = ['antecedent', 'apposition', 'has_relative', 'head_noun', 'list_start', 'negated',
           'qualifier_only', 'subject', 'without_place_relative']

_NOUN_PHRASE = frozenset({'NOUN', 'PROPN', 'ADJ', 'NUM', 'X', 'PARTICIPLE'})


def qualifier_only(content: Sequence[str]) -> bool:
    """Return True for a part of attribute words only ("light or dark")."""
    adjectives = load_vocabulary().attribute_words
    return all(w in adjectives or w in ('and', 'or') for w in content)


def subject(words: Sequence[str]) -> List[str]:
    """Return the words before a modal verb once they hold content, else all words."""
    for k, word in enumerate(words):
        if word in MODALS and content_words(words[:k]):
            return list(words[:k])
    return list(words)


def negated(words: Sequence[str], tags: Tags) -> bool:
    """Return True when a negation of `words` governs the placing.

    A negation before another verb than the placing one negates that verb, not the placing:
    "don't forget to put the candles on the mantel" places them.
    """
    for k, word in enumerate(words):
        if word not in NEGATIONS:
            continue
        between = []
        for later in words[k + 1:]:
            if is_placing(later, tags):
                break
            between.append(later)
        else:
            return True   # "not on the counter": no verb of its own
        if not any('VERB' in tags_of(w, tags) for w in between):
            return True
    return False


def head_noun(rule) -> str:
    """Return the last word of a rule's category ('' when it has none)."""
    if rule is None or not rule.category:
        return ''
    return rule.category.split()[-1]


def apposition(words: List[str]) -> List[str]:
    """Fold "the red potatoes the little ones" into "the little red potatoes".

    "ones" opening a second noun phrase right after a first one is that first noun.
    """
    k = next((i for i, w in enumerate(words) if w in PRO_FORMS), None)
    if k is None:
        return words
    d = next((i for i in range(k - 1, -1, -1) if words[i] in DETERMINERS), None)
    if not d or not content_words(words[d - 1:d]):
        return words
    first = next(i for i in range(d) if content_words(words[i:i + 1]))
    return words[:first] + words[d + 1:k] + words[first:d] + words[k + 1:]


def antecedent(rule, tags: Tags) -> List[str]:
    """Return what "ones" stands for after `rule`: its parts without their attributes.

    "the small pots and pans go right and the big ones left": the big pots and pans; "the
    clothes that need washing ..., the washed ones ...": the washed clothes; "the wide
    trays ..., the narrow ones": the narrow trays (an adjective before the noun goes too).
    """
    if rule is None or not rule.category:
        return []
    adjectives = load_vocabulary().attribute_words
    heads: List[str] = []
    for part in rule.parts or [rule.category]:
        words = part.split()
        words = words[len(leading_attributes(words, adjectives)):]
        while len(words) > 1 and tags_of(words[0], tags) == {'ADJ'}:
            words = words[1:]
        head = ' '.join([w for w in words if w not in adjectives] or words)
        if head and head not in heads:
            heads.append(head)
    return ' and '.join(heads).split() or rule.category.split()[-1:]


def list_start(parts: Sequence[List[str]], chosen: int, tags: Tags) -> Optional[int]:
    """Return the first part of a comma list that ends with part `chosen`, else None.

    "the stapler, the tape and the glue": parts that are bare noun phrases before a part
    that joins its last two with "and" or "or" are one list with it.
    """
    if not {'and', 'or'} & set(parts[chosen]):
        return None
    start = chosen
    while start > 0:
        content = content_words(parts[start - 1])
        if not content or not all(tags_of(w, tags) & _NOUN_PHRASE for w in content):
            break
        start -= 1
    return start if start < chosen else None


def without_place_relative(segment: List[str], tags: Tags) -> List[str]:
    """Drop a relative clause on the place before: "in the fridge | where the drinks go".

    It says which place, not what goes in the next: the words up to its verb go.
    """
    k = next((i for i, w in enumerate(segment) if w.isalnum()), None)
    if k is None or segment[k] not in ('where', 'which'):
        return segment
    verb = next((i for i in range(k + 1, len(segment))
                 if 'VERB' in tags_of(segment[i], tags)), None)
    return segment[verb + 1:] if verb is not None else segment


def has_relative(segment: Sequence[str], tags: Tags) -> bool:
    """Return True when a clause holds a relative word ("anything that gets left ...")."""
    return any('WH' in tags_of(w, tags) for w in segment)
