"""Telegraphic lists: "drinks middle shelf snacks top shelf" read as item -> receptacle pairs."""

from __future__ import annotations

from typing import Any, List, Sequence, Tuple

from planner_pkg.core.language.normalize import Normalized, Rewrite, words

__all__ = ['parts', 'run_on_placements', 'telegraphic']

# Parts of speech that make a clause a sentence, not a list (a list's names may keep their
# articles: "the chairs the back hatch").
NOT_IN_LISTS = {'ADP', 'AUX', 'PRON', 'ADV', 'SCONJ', 'PART'}


def parts(edit: Any) -> List[Tuple[int, int]]:
    """Return the parts of each sentence between commas, semicolons, colons and brackets."""
    spans = []
    for start, end in edit.sentences:
        cut = start
        for k in range(start, end):
            if edit.doc[k].text in {',', ';', ':', '(', ')'}:
                spans.append((cut, k))
                cut = k + 1
        spans.append((cut, end))
    return [(s, e) for s, e in spans if e > s]


def telegraphic(edit: Any, out: Normalized, mentions: Sequence[Tuple[int, int]]) -> None:
    """Read "drinks middle shelf snacks top shelf" as "drinks -> middle shelf, snacks -> ...".

    Each part of a sentence between commas is a list or not on its own: "the cups go in the
    sink, plates rack" has one. A part that is not a list may hold one between its "and"s
    ("water on the bottom shelf and sugary drinks middle shelf").
    """
    for start, end in parts(edit):
        if _as_list(edit, out, start, end, mentions):
            continue
        cuts = [k for k in range(start, end) if edit.alive[k] and edit.lower[k] == 'and']
        if cuts:
            for begin, stop in zip([start] + [c + 1 for c in cuts], cuts + [end]):
                _as_list(edit, out, begin, stop, mentions)


def _as_list(edit: Any, out: Normalized, start: int, end: int,
             mentions: Sequence[Tuple[int, int]]) -> bool:
    """Rewrite tokens [start, end) as item -> receptacle pairs if they are a list of them."""
    doc = edit.doc
    verbs = words()['placement_verbs']
    scope = words()['scope_words']
    live = edit.words(start, end)
    while live and edit.lower[live[0]] == 'then':   # "... and then the chairs the hatch"
        live = live[1:]
    inside = [(s, e) for s, e in mentions if start <= s and e <= end and edit.alive[s]]
    named = {k for s, e in inside for k in range(s, e)}
    # a list is names and places only: any verb, preposition or adverb ("toys anywhere but
    # the big blue bin") makes it a sentence, not a list; the names may have their articles
    # ("the chairs the back hatch"); scope words ("everything else") name objects
    if not inside or '->' in doc[start:end].text or any(
            (doc[k].pos_ in NOT_IN_LISTS and doc[k].lower_ not in scope)
            or edit.lemma[k] in verbs
            or (doc[k].pos_ == 'CCONJ' and doc[k].lower_ != 'and')
            for k in live if k not in named):
        return False
    cursor, changed = start, []
    for s, e in inside:
        items = [k for k in live if cursor <= k < s
                 and doc[k].pos_ not in {'INTJ', 'CCONJ', 'DET'}]
        if items:
            at = s - 1 if s - 1 > items[-1] and doc[s - 1].pos_ == 'DET' else s
            edit.insert_before[at] = '->'
            changed.append(doc[s:e].text)
        cursor = e
    if changed:
        for _, e in inside[:-1]:
            if e < end:
                edit.replace[e - 1] = doc[e - 1].text + ','
        out.rewrites.append(Rewrite('telegraphic', doc[start:end].text, ', '.join(changed)))
    return bool(changed)


def run_on_placements(edit: Any, out: Normalized, mentions: Sequence[Tuple[int, int]]) -> None:
    """Mark where a run-on list of placements starts its next one, with a comma.

    "pins in the pincushion thread on the spool rack": after a receptacle, a few words naming
    things and then a place preposition before the next receptacle start a new placement;
    without the comma a reader takes "pincushion thread" for one receptacle. Words that are
    not names (a verb other than a plural the tagger read as one, "please", "and") leave the
    sentence as it is ("the mugs on the shelf go in the sink" places the mugs once).
    """
    doc = edit.doc
    places = words()['target_prepositions']
    verbs = words()['placement_verbs']
    spans = sorted((s, e) for s, e in mentions if edit.alive[s])
    for (_, end), (nxt, _) in zip(spans, spans[1:]):
        between = edit.words(end, nxt)
        while between and doc[between[-1]].pos_ == 'DET':
            between.pop()
        if len(between) < 2 or edit.lower[between[-1]] not in places:
            continue
        things = between[:-1]
        if edit.lemma[things[-1]] in verbs and doc[things[-1]].pos_ in {'VERB', 'AUX'}:
            things = things[:-1]   # "... the kettle goes in ..."
        if not things or len(things) > 4 or not all(_a_name(edit, k) for k in things) \
                or any(doc[k].text in {',', ';', ':'} for k in range(end, things[0])):
            continue
        edit.replace[end - 1] = edit.replace.get(end - 1, doc[end - 1].text) + ','
        out.rewrites.append(Rewrite('run_on', doc[end - 1:things[-1] + 1].text))


def _a_name(edit: Any, k: int) -> bool:
    """Return True for a word that can be part of the name of things ("baby wipes")."""
    token = edit.doc[k]
    if token.pos_ in {'NOUN', 'PROPN', 'ADJ', 'NUM'} or token.lower_ in words()['determiners']:
        return True
    # the tagger often reads a plural noun as a verb: "wipes", "lights"
    return token.tag_ == 'VBZ' and edit.lemma[k] not in words()['placement_verbs']
