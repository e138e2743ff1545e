"""Telegraphic lists: "drinks middle shelf snacks top shelf" read as item -> receptacle pairs."""

from __future__ import annotations

from typing import Any, List, Sequence, Tuple

from planner_pkg.core.language.normalize import Normalized, Rewrite, words

__all__ = ['parts', 'telegraphic']

# Parts of speech that make a clause a sentence, not a list.
NOT_IN_LISTS = {'ADP', 'DET', 'AUX', 'PRON', 'ADV', 'SCONJ', 'PART'}


def parts(edit: Any) -> List[Tuple[int, int]]:
    """Return the parts of each sentence between commas, semicolons and colons."""
    spans = []
    for start, end in edit.sentences:
        cut = start
        for k in range(start, end):
            if edit.doc[k].text in {',', ';', ':'}:
                spans.append((cut, k))
                cut = k + 1
        spans.append((cut, end))
    return [(s, e) for s, e in spans if e > s]


def telegraphic(edit: Any, out: Normalized, mentions: Sequence[Tuple[int, int]]) -> None:
    """Read "drinks middle shelf snacks top shelf" as "drinks -> middle shelf, snacks -> ...".

    Each part of a sentence between commas is a list or not on its own: "the cups go in the
    sink, plates rack" has one.
    """
    doc = edit.doc
    verbs = words()['placement_verbs']
    scope = words()['scope_words']
    for start, end in parts(edit):
        live = edit.words(start, end)
        inside = [(s, e) for s, e in mentions if start <= s < end and edit.alive[s]]
        named = {k for s, e in inside for k in range(s, e)}
        # a list is names and places only: any verb, preposition, determiner or adverb
        # ("toys anywhere but the big blue bin") makes it a sentence, not a list; scope
        # words ("everything else") name objects
        if not inside or '->' in doc[start:end].text or any(
                (doc[k].pos_ in NOT_IN_LISTS and doc[k].lower_ not in scope)
                or edit.lemma[k] in verbs
                or (doc[k].pos_ == 'CCONJ' and doc[k].lower_ != 'and')
                for k in live if k not in named):
            continue
        cursor, changed = start, []
        for s, e in inside:
            items = [k for k in live if cursor <= k < s and doc[k].pos_ not in {'INTJ', 'CCONJ'}]
            if items:
                edit.insert_before[s] = '->'
                changed.append(doc[s:e].text)
            cursor = e
        if changed:
            for _, e in inside[:-1]:
                if e < end:
                    edit.replace[e - 1] = doc[e - 1].text + ','
            out.rewrites.append(Rewrite('telegraphic', doc[start:end].text,
                                        ', '.join(changed)))
