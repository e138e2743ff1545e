"""Named examples of a category in a request: "small snow gear like gloves and scarves"."""

from __future__ import annotations

from typing import List, Sequence, Tuple

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.vocabulary import load_vocabulary
from planner_pkg.core.language.words import DETERMINERS, EXAMPLE_MARKERS

# "I'd like them in the box": after these words "like" is the verb, not a list of examples.
_LIKE_AS_VERB_AFTER = frozenset(lexicon_data()['reader']['like_as_verb_after'])
_OPENERS = (['such', 'as'], ['for', 'example'])


def is_example_list(part: Sequence[str]) -> bool:
    """Return True when a part of a clause only lists examples ("such as the red ones")."""
    return part[0] in EXAMPLE_MARKERS or list(part[:2]) in _OPENERS


def split_examples(part: List[str]) -> Tuple[List[str], List[str]]:
    """Split "small snow gear like gloves" into the category and its named examples."""
    for k in range(1, len(part)):
        if part[k] in EXAMPLE_MARKERS or part[k:k + 2] == ['such', 'as']:
            if part[k] == 'like' and part[k - 1] in _LIKE_AS_VERB_AFTER:
                continue
            return part[:k], example_names(part[k:])
    return part, []


def example_names(part: Sequence[str]) -> List[str]:
    """Return the names an example list gives, without its marker, fillers and articles."""
    words = list(part)
    words = words[2:] if words[:2] in _OPENERS else words[1:]
    names: List[str] = []
    current: List[str] = []
    fillers = load_vocabulary().fillers
    for word in words:
        if word in fillers:
            continue
        if word in ('and', 'or') or word in DETERMINERS:
            if current:
                names.append(' '.join(current))
                current = []
            continue
        current.append(word)
    if current:
        names.append(' '.join(current))
    return names
