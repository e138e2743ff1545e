"""Receptacle-first clauses: "bin two is for the bottles" -> "the bottles -> bin two".

"crate one gets the blocks" and "the desk is where the laptop lives" are the same shape.
English often names the place first and the things after a verb of receiving. The readers
expect the things first, so the front end turns such a clause round into the plain
"<things> -> <receptacle>" (the notes style every reader knows). A clause counts when it
starts (after a determiner) with a receptacle mention, goes on with one of the lexicon's
`receiving_verbs` (or "be for", or "be where ... <verb>"), and names things after it. Words
are the lexicon's; the clause is found on spaCy's lemmas.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence, Tuple

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.normalize import Normalized, Rewrite, words

__all__ = ['directional_particles', 'fronted_places', 'not_corrections', 'receptacle_subjects',
           'subordinate_asides', 'verbs_before_placing']

CLAUSE_BREAKS = {',', ';', '.', '!', '?', 'and', 'then', 'but', 'while'}
PRO_FORMS = frozenset(lexicon_data()['pro_forms'])


def receptacle_subjects(edit: Any, out: Normalized, mentions: Sequence[Tuple[int, int]]) -> None:
    """Turn every receiving clause round; record each in `out`."""
    doc = edit.doc
    mentions = sorted(set(mentions) | set(edit.names))
    for start, end in mentions:
        first = _clause_start(edit, start) if edit.alive[start] else None
        if first is None:
            continue
        found = _receiving(edit, end)
        if found is None:
            continue
        items_start, verb = found
        stop = _clause_end(edit, items_start, mentions)
        items = [k for k in range(items_start, min(stop, verb or stop)) if edit.alive[k]]
        if not items or any((s <= k < e) for s, e in mentions for k in items):
            continue
        place = ' '.join(edit.replace.get(k, doc[k].text) for k in range(start, end)
                         if edit.alive[k])
        things = ' '.join(edit.replace.get(k, doc[k].text) for k in items)
        _rewrite(edit, out, 'receptacle_first', (first, stop), f'{things} -> {place}')


def _rewrite(edit: Any, out: Normalized, kind: str, span: Tuple[int, int], text: str) -> None:
    """Put `text` in place of the words of `span`; record the rewrite in `out`."""
    first, stop = span
    said = edit.doc[first:stop].text
    edit.drop(first, stop)
    edit.alive[first] = True
    edit.replace[first] = text
    out.rewrites.append(Rewrite(kind, said, text))


def _clause_start(edit: Any, start: int) -> Optional[int]:
    """Return where the clause starts when only determiners precede `start` in it, else None."""
    before = _before_phrase(edit, start)
    k = -1 if before is None else before
    first = next(j for j in range(k + 1, start + 1) if edit.alive[j])
    if k < 0 or edit.lower[k] in CLAUSE_BREAKS or edit.doc[k].pos_ in {'INTJ', 'ADV'} and (
            k == 0 or edit.lower[k - 1] in CLAUSE_BREAKS):
        return first
    return None


def _next_alive(edit: Any, k: int) -> Optional[int]:
    while k < len(edit.doc) and not edit.alive[k]:
        k += 1
    return k if k < len(edit.doc) else None


def _receiving(edit: Any, end: int) -> Optional[Tuple[int, Optional[int]]]:
    """Return (where the items start, the verb after them or None) after a receptacle.

    "is for X", "gets X", "holds X": the items follow (no verb after them). "is where X go":
    the items stand between "where" and the verb, which is dropped with them. None when the
    receptacle is not followed by a verb of receiving.
    """
    verb = _next_alive(edit, end)
    if verb is not None and edit.lower[verb] in ('that', 'which'):
        verb = _next_alive(edit, verb + 1)   # "crate three that's for the cords"
    if verb is None:
        return None
    lemma = edit.lemma[verb]
    after = _next_alive(edit, verb + 1)
    if after is None:
        return None
    if lemma == 'be':   # "is the place for X" as "is for X"
        after = _after_role(edit, after)
    if lemma == 'be' and edit.lower[after] == 'for':
        first = _next_alive(edit, after + 1)
        return (first, None) if first is not None else None
    if lemma in words()['receiving_verbs'] and edit.doc[verb].pos_ in {'VERB', 'AUX'}:
        return after, None
    if lemma == 'be' and edit.lower[after] == 'where':
        first = _next_alive(edit, after + 1)
        if first is None:
            return None
        verbs = words()['placement_verbs']
        last = next((k for k in range(first, len(edit.doc)) if edit.alive[k]
                     and edit.lemma[k] in verbs), None)
        if last is None or last == first:
            return None
        return first, last
    return None


def _after_role(edit: Any, k: int) -> int:
    """Return where "the place for X" goes on after "the place" ("for"), else `k`."""
    j = k
    if edit.doc[j].pos_ == 'DET':
        j = _next_alive(edit, j + 1)
    if j is None or edit.lower[j] not in words()['place_nouns']:
        return k
    after = _next_alive(edit, j + 1)
    return after if after is not None and edit.lower[after] == 'for' else k


def fronted_places(edit: Any, out: Normalized, mentions: Sequence[Tuple[int, int]]) -> None:
    """Put a place named first after its things ("on the hook, the robe").

    Also "in the fridge goes the milk", "under the sink is the place for the sprays": the
    clause must open with a target preposition and name things after the place.
    """
    mentions = sorted(set(mentions) | set(edit.names))
    places = words()['target_prepositions']
    for start, end in mentions:
        prep = _before_phrase(edit, start)
        if prep is None or edit.lower[prep] not in places or not edit.alive[start]:
            continue
        if not _opens_clause(edit, prep):
            continue
        k = _next_alive(edit, end)
        if k is not None and edit.doc[k].text == ',':
            k = _next_alive(edit, k + 1)
        if k is not None and edit.lemma[k] in words()['placement_verbs'] | {'be'}:
            k = _next_alive(edit, k + 1)   # "in the fridge goes the milk"
            role = _after_role(edit, k) if k is not None else k
            if role != k:   # "... is the place for the sprays"
                k = _next_alive(edit, role + 1)
        if k is None:
            continue
        stop = _clause_end(edit, k, mentions)
        things = [j for j in range(k, stop) if edit.alive[j]]
        if not any(edit.doc[j].pos_ in {'NOUN', 'PROPN'} for j in things) or \
                any(s <= j < e for s, e in mentions for j in things):
            continue
        place = ' '.join([edit.lower[prep]] + [edit.replace.get(j, edit.doc[j].text)
                                               for j in range(prep + 1, end) if edit.alive[j]])
        text = ' '.join(edit.replace.get(j, edit.doc[j].text) for j in things)
        _rewrite(edit, out, 'place_first', (prep, stop), f'{text} {place}')


def _before_phrase(edit: Any, start: int) -> Optional[int]:
    """Return the live word before a phrase and its determiners, or None at the start."""
    k = start - 1
    while k >= 0 and (not edit.alive[k] or edit.doc[k].pos_ == 'DET'):
        k -= 1
    return k if k >= 0 else None


def _opens_clause(edit: Any, k: int) -> bool:
    """Return True when no live word precedes `k` in its clause."""
    j = k - 1
    while j >= 0 and not edit.alive[j]:
        j -= 1
    return j < 0 or edit.lower[j] in CLAUSE_BREAKS


def _clause_end(edit: Any, k: int, mentions: Sequence[Tuple[int, int]]) -> int:
    """Return where the clause of items from `k` ends: a break before another clause."""
    starts = {s for s, _ in mentions}
    doc = edit.doc
    while k < len(doc):
        if doc[k].text in {',', ';', '.', '!', '?'}:
            return k
        if edit.lower[k] in CLAUSE_BREAKS - {','} and _starts_clause(edit, k + 1, starts):
            return k
        k += 1
    return k


def _starts_clause(edit: Any, k: int, starts: set) -> bool:
    """Return True when a receptacle (after determiners) or a verb starts at `k`."""
    while k < len(edit.doc) and (not edit.alive[k] or edit.doc[k].pos_ == 'DET'):
        k += 1
    return k in starts or (k < len(edit.doc) and edit.doc[k].pos_ in {'VERB', 'AUX', 'PRON'})


# ------------------------------------------------------------------ "not X, the Y one"

_PHRASE = {'DET', 'ADJ', 'NOUN', 'PROPN', 'NUM'}


def _phrase(edit: Any, k: int) -> Tuple[int, int]:
    """Return the [k, end) run of phrase words from `k`, with one leading preposition."""
    doc = edit.doc
    end = k + 1 if k < len(doc) and doc[k].pos_ == 'ADP' else k
    end += 1 if end < len(doc) and doc[end].pos_ == 'DET' else 0
    while end < len(doc) and edit.alive[end] and (doc[end].pos_ in _PHRASE - {'DET'}
                                                   or edit.lower[end] in PRO_FORMS):
        end += 1
    return k, end


def not_corrections(edit: Any, out: Normalized) -> None:
    """Read "the cookware not the top cabinet the bottom one" as "... -> the bottom cabinet".

    A spoken correction without a marker: "not" and a phrase, straight away another phrase
    (from a determiner or a preposition) with the same head noun or "one" for it. The first
    phrase is dropped and "one" takes its head noun; with no preposition before either
    phrase the corrected one gets the arrow every reader takes as "goes to".
    """
    doc = edit.doc
    for i in range(len(doc) - 3):
        if not edit.alive[i] or edit.lower[i] != 'not':
            continue
        _, wrong_end = _phrase(edit, i + 1)
        start, end = _phrase(edit, wrong_end)
        if wrong_end - i < 3 or end - start < 2 or doc[start].pos_ not in {'DET', 'ADP'}:
            continue
        wrong_head = doc[wrong_end - 1]
        if wrong_head.pos_ not in {'NOUN', 'PROPN'}:
            continue
        if edit.lower[end - 1] in PRO_FORMS:
            edit.replace[end - 1] = wrong_head.text
        elif edit.lemma[end - 1] != edit.lemma[wrong_end - 1]:
            continue
        dropped = edit.drop(i, wrong_end)
        preposition = doc[i + 1].pos_ == 'ADP' or doc[start].pos_ == 'ADP' or (
            i > 0 and doc[i - 1].pos_ == 'ADP')
        if not preposition and i > 0 and doc[i - 1].pos_ in {'NOUN', 'PROPN'}:
            edit.insert_before[start] = '->'
        out.rewrites.append(Rewrite('self_repair', dropped, doc[start:end].text))


# ------------------------------------------------------------------ particles


def directional_particles(edit: Any, out: Normalized) -> None:
    """Drop the particle of a placing verb before its place: "go out on the counter".

    "go up on the shelf", "put the cups back in the cabinet": spaCy's particle or adverb of
    the verb, right before a place preposition, says nothing about where; left in, a reader
    takes it for part of the things' name ("ingredients out"). A word that is itself a place
    ("next to", "under", "in front of") stays, and so does any word outside spaCy's closed
    list of function words (the tagger once read "outerwear" as a particle).
    """
    doc = edit.doc
    places = words()['target_prepositions']
    keep = places | set(words()['relations']) | set(words()['front'])
    verbs = words()['placement_verbs']
    for k in range(len(doc) - 1):
        token = doc[k]
        if not edit.alive[k] or token.dep_ not in {'prt', 'advmod'} or not token.is_stop or \
                token.pos_ not in {'ADP', 'ADV'} or edit.lower[k] in keep:
            continue
        after = next((j for j in range(k + 1, len(doc)) if edit.alive[j]), None)
        if after is None or edit.lower[after] not in places or \
                edit.lemma[token.head.i] not in verbs:
            continue
        out.rewrites.append(Rewrite('filler', edit.drop(k, k + 1)))


def verbs_before_placing(edit: Any, out: Normalized) -> None:
    """Drop a verb joined to the placing verb after it: "they get rolled up and stored in ...".

    What is done to the things on the way ("rolled up", "washed and") says nothing about
    where they go; a reader would take the verb for part of their name.
    """
    doc = edit.doc
    verbs = words()['placement_verbs']
    for token in doc:
        placing = [c for c in token.children if c.dep_ == 'conj' and c.pos_ == 'VERB'
                   and c.lemma_.lower() in verbs and c.i > token.i]
        if token.pos_ != 'VERB' or token.lemma_.lower() in verbs or not placing \
                or not edit.alive[token.i]:
            continue
        end = placing[0].i
        if any(doc[j].pos_ not in {'ADP', 'ADV', 'CCONJ', 'PART'}
               for j in range(token.i + 1, end)):
            continue   # another phrase between: "wash the cups and put them ..."
        out.rewrites.append(Rewrite('filler', edit.drop(token.i, end)))


# ------------------------------------------------------------------ "..., before i get home"


def subordinate_asides(edit: Any, out: Normalized,
                       mentions: Sequence[Tuple[int, int]]) -> None:
    """Drop a subordinate clause of time or condition that places nothing.

    "put the mail on the table before i get home", "once you finish, put the shoes on the
    rack": the clause opened by one of the lexicon's `aside_openers` (spaCy's `mark` of an
    adverbial clause) with a verb that places nothing and no receptacle or place preposition in
    it. A clause that names a place ("if the box is full, put them on the shelf", "if the
    markers are in there too") is a rule and stays.
    """
    doc = edit.doc
    openers = words()['aside_openers']
    verbs = words()['placement_verbs']
    places = words()['target_prepositions']
    starts = {s for s, _ in mentions}
    for token in doc:
        head = token.head
        if token.pos_ != 'SCONJ' or token.lower_ not in openers or head.dep_ != 'advcl' \
                or not edit.alive[token.i] or edit.lemma[head.i] in verbs:
            continue
        start, end = head.left_edge.i, head.right_edge.i + 1
        if start != token.i or any(start <= s < end for s in starts) or any(
                edit.lower[k] in places for k in range(start, end)):
            continue   # "if the markers are in there too": it says where things are
        rest = [k for k in edit.words() if not start <= k < end]
        if not any(s in rest for s in starts) and not any(edit.lemma[k] in verbs for k in rest):
            continue   # the clause is all there is: nothing else asks
        if end < len(doc) and doc[end].text == ',':
            end += 1
        elif start > 0 and doc[start - 1].text == ',':
            start -= 1
        out.rewrites.append(Rewrite('chit_chat', edit.drop(start, end)))
