"""The effective rules of a preference history, as the gate reads them (parse once, carry it).

Each accepted text is read once (speech and chat front end, then the gate's parser) into
`PreferenceRule`s: items, receptacle (the scene's name where one matches), relation and
negation, with the revision and the words they came from. A later text overrides earlier
rules about the same items: its rule replaces theirs, and "not in X" removes "in X". The
node publishes the result on /preference, so consumers need not read the texts again.
"""

from __future__ import annotations

from dataclasses import replace
import re
from typing import Dict, List, Optional, Sequence, Tuple

from planner_pkg.core.language import normalize
from planner_pkg.core.types import PreferenceRule
from planner_pkg.gate.parsing import Assignment, parse_request
from planner_pkg.gate.text import Lexicon, load_lexicon

__all__ = ['effective_rules', 'rules_of']


def rules_of(text: str, revision: int, receptacles: Sequence[str] = (),
             lexicon: Optional[Lexicon] = None) -> List[PreferenceRule]:
    """Return the rules one accepted text states, in the order it states them."""
    plain = normalize(text, receptacles).text
    request = parse_request(plain, receptacles, lexicon or load_lexicon())
    return [_rule(a, revision, text, plain, receptacles) for a in request.assignments]


def effective_rules(history: Sequence[str], receptacles: Sequence[str] = (),
                    lexicon: Optional[Lexicon] = None,
                    first_revision: int = 0) -> List[PreferenceRule]:
    """Return the rules in force after every text of `history` (oldest first).

    `history[i]` was accepted at preference revision `first_revision + i` (0: a history that
    starts at the summary; a forget starts it again at a later revision).
    """
    lexicon = lexicon or load_lexicon()
    rules: List[PreferenceRule] = []
    for revision, text in enumerate(history, start=first_revision):
        for rule in rules_of(text, revision, receptacles, lexicon):
            rules = [kept for old in rules for kept in _without(old, rule)]
            rules.append(rule)
    return rules


def _without(old: PreferenceRule, new: PreferenceRule) -> List[PreferenceRule]:
    """Return what stays of `old` once `new` is said: its items that `new` does not name.

    A new placement overrides every earlier rule about its items; a new "not in X" only the
    earlier "in X".
    """
    if new.negated and old.receptacle != new.receptacle:
        return [old]
    named = {i.lower() for i in new.items}
    left = tuple(i for i in old.items if i.lower() not in named)
    if len(left) == len(old.items):
        return [old]
    return [replace(old, items=left)] if left else []


def _rule(assignment: Assignment, revision: int, text: str, plain: str,
          receptacles: Sequence[str]) -> PreferenceRule:
    items = tuple(item.text for item in assignment.items)
    said = assignment.receptacle_text
    return PreferenceRule(revision=revision, text=text, span=_span(plain, items, said),
                          items=items, receptacle=_ground(said, receptacles),
                          relation=assignment.relation, negated=assignment.negated)


def _ground(said: str, receptacles: Sequence[str]) -> str:
    """Return the scene's name for a receptacle phrase, else the phrase as said.

    A name matches with the same words, or with the same head noun and every modifier the
    phrase has (one such name only).
    """
    words = said.lower().split()
    by_words: Dict[Tuple[str, ...], str] = {tuple(r.lower().split()): r for r in receptacles}
    if tuple(words) in by_words:
        return by_words[tuple(words)]
    matches = [name for key, name in by_words.items()
               if words and key[-1] == words[-1] and set(words[:-1]) <= set(key[:-1])]
    return matches[0] if len(matches) == 1 else said


def _span(plain: str, items: Tuple[str, ...], receptacle: str) -> str:
    """Return the words of `plain` from the first item to the receptacle (or the item)."""
    lower = plain.lower()
    starts = [lower.find(i.lower()) for i in items if i and lower.find(i.lower()) >= 0]
    start = min(starts) if starts else 0
    at = lower.find(receptacle.lower(), start) if receptacle else -1
    end = at + len(receptacle) if at >= 0 else (max(starts) + len(items[-1]) if starts
                                                 else len(plain))
    return re.sub(r'\s+', ' ', plain[start:end]).strip(' ,;.')
