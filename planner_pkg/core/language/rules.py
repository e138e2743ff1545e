"""The rules of a preference history, read once and carried (`Preference.rules`).

Each accepted text is parsed once (`parse`) into `PreferenceRule`s with the revision and the
words they came from. Every rule is kept, oldest first, because a later request is read
against the earlier ones ("the rest", "where the plates go", "swap those two"); a rule whose
items later rules all place elsewhere, or whose placement a later "not in X" denies, is
marked `in_force=False`, so the rules in force are the effective preference.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Dict, FrozenSet, List, Optional, Sequence

from planner_pkg.core.language.clauses import Reading
from planner_pkg.core.language.parse import parse, preference_rules, reading_of
from planner_pkg.core.language.words import name_tokens
from planner_pkg.core.types import Preference, PreferenceRule

__all__ = ['accepted_texts', 'history_rules', 'in_force', 'preference_rules_of',
           'readings_from_rules', 'rules_of']


def rules_of(text: str, revision: int, receptacles: Sequence[str] = (),
             objects: Sequence[str] = ()) -> List[PreferenceRule]:
    """Return the rules one accepted text states, in the order it states them."""
    return preference_rules(parse(text, receptacles, objects), revision)


def history_rules(history: Sequence[str], receptacles: Sequence[str] = (),
                  objects: Sequence[str] = (), first_revision: int = 0) -> List[PreferenceRule]:
    """Return the rules of every text of `history` (oldest first), marked in force or not.

    `history[i]` was accepted at preference revision `first_revision + i` (0: a history that
    starts at the summary; a forget starts it again at a later revision).
    """
    rules: List[PreferenceRule] = []
    for revision, text in enumerate(history, start=first_revision):
        rules += rules_of(text, revision, receptacles, objects)
    return _mark_overridden(rules)


def accepted_texts(preference: Preference) -> List[str]:
    """Return the accepted texts of `preference`, oldest first (its text alone if no history)."""
    return list(preference.history) or ([preference.text] if preference.text else [])


def _first_revision(preference: Preference, history: Sequence[str]) -> int:
    """Return the revision at which `history[0]` was accepted."""
    return max(0, preference.revision - len(history) + 1)


def preference_rules_of(preference: Preference, receptacles: Sequence[str] = (),
                        objects: Sequence[str] = ()) -> List[PreferenceRule]:
    """Return the rules of `preference`'s history, at the revisions its texts were accepted."""
    history = accepted_texts(preference)
    return history_rules(history, receptacles, objects,
                         first_revision=_first_revision(preference, history))


def in_force(rules: Sequence[PreferenceRule]) -> List[PreferenceRule]:
    """Return the rules no later rule has overridden: the effective preference."""
    return [r for r in rules if r.in_force]


def _key(item: str) -> FrozenSet[str]:
    return frozenset(name_tokens(item))


def _mark_overridden(rules: List[PreferenceRule]) -> List[PreferenceRule]:
    """Mark the rules a later text overrides for every item they name.

    A placement is overridden by later placements of its items (anywhere) and by a later
    "not in X" for its own receptacle; a "not in X" only by a later placement in X.
    """
    out = []
    for k, rule in enumerate(rules):
        later = [r for r in rules[k + 1:] if r.revision > rule.revision and r.scope != 'swap']
        same = [r for r in later if r.receptacle == rule.receptacle]
        if rule.negated:
            gone = {_key(i) for r in same if not r.negated for i in r.items}
        else:
            gone = {_key(i) for r in later if not r.negated for i in r.items} | \
                {_key(i) for r in same if r.negated for i in r.items}
        keys = {_key(i) for i in rule.items}
        overridden = rule.scope == 'plain' and bool(keys) and keys <= gone
        out.append(replace(rule, in_force=not overridden))
    return out


def readings_from_rules(preference: Preference, receptacles: Sequence[str]
                        ) -> Optional[List[Reading]]:
    """Return one `Reading` per history text from `preference.rules`, or None if they do not fit.

    They fit when each rule was read by this reader (its plain rules have a category; an
    older reader gave none) from the text at its revision, grounded to this scene's names;
    otherwise (no rules yet, another scene, another history) the caller reads the texts.
    """
    history = accepted_texts(preference)
    if not preference.rules or not history:
        return None
    first = _first_revision(preference, history)
    by_text: Dict[int, List[PreferenceRule]] = {}
    known = set(receptacles)
    for rule in preference.rules:
        index = rule.revision - first
        if not 0 <= index < len(history) or rule.text != history[index] or \
                not (rule.category or rule.scope != 'plain'):
            return None
        named = rule.receptacles if rule.scope == 'swap' else [rule.receptacle] \
            if rule.receptacle else []
        if any(name not in known for name in named):
            return None
        by_text.setdefault(index, []).append(rule)
    return [reading_of(by_text.get(i, []), i) for i in range(len(history))]
