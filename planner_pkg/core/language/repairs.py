"""Self-repairs of the front end: in "X <marker> Y" keep Y and drop the part of X it restates.

The markers ("no wait", "i mean", "sorry", "or rather", "actually", a typed "*") are the
lexicon's `marker_tokens`; what Y restates is read from spaCy's parts of speech.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

from planner_pkg.core.language.normalize import Normalized, Rewrite, _match_at, words
from planner_pkg.core.language.spoken import _NOUNISH

# Parts of speech a repair may restate: "the left no wait the right drawer" (DET), "on the
# shelf sorry in the box" (ADP), "cups i mean mugs" (NOUN), "top no bottom shelf" (ADJ).
_ALIGNABLE = {'DET', 'ADP', 'NOUN', 'PROPN', 'ADJ', 'NUM', 'VERB', 'PRON', 'ADV'}
# Words a phrase repair starts with ("... actually yeah the hooks", "... no wait on the rack").
_PHRASE_STARTS = {'DET', 'ADP', 'NOUN', 'PROPN', 'ADJ', 'NUM'}
# A bare "no" repairs only right after a finished phrase: "bin one no bin two".
_PHRASE_ENDS = {'NOUN', 'PROPN', 'NUM', 'ADJ'}
_CONTENT = {'NOUN', 'PROPN', 'ADJ', 'NUM'}


def self_repairs(edit: Any, out: Normalized) -> None:
    """In "X <marker> Y" drop the part of X that Y restates, and the marker."""
    doc = edit.doc
    i = 0
    while i < len(doc):
        marker = _match_at(edit.lower, i, words()['marker_tokens']) if edit.alive[i] else ()
        bare_no = not marker and edit.alive[i] and doc[i].lower_ == 'no' and i > 0 and \
            doc[i - 1].pos_ in _PHRASE_ENDS
        if not marker and not bare_no:
            i += 1
            continue
        marker = marker or ('no',)
        end = i + len(marker)
        start, stop = next(span for span in edit.sentences if span[0] <= i < span[1])
        after = edit.words(end, stop)
        before = edit.words(start, i)
        # a phrase repair starts at its first word past discourse ("actually yeah the
        # hooks"); a clause ("i mean yeah swap those two") is not aligned word by word
        opening = words()['clause_openers'] | words()['hesitations']
        first = next((k for k in after if doc[k].lower_ not in opening), None) \
            if after else None
        if first is None or doc[first].pos_ not in _PHRASE_STARTS:
            first = after[0] if after else None
        start = _reparandum(doc, before, first, after) if before and after else None
        if start is None and bare_no:
            pass  # "put no toys on the bed": a negation, not a repair
        elif start is None and len(marker) == 1 and doc[i].pos_ == 'ADV':
            pass  # "Actually, put ...": an adverb of the sentence when it repairs nothing
        elif start is None:
            out.rewrites.append(Rewrite('filler', edit.drop(i, end)))
        else:
            dropped = edit.drop(start, first)
            out.rewrites.append(Rewrite('self_repair', dropped, doc[first].text))
        i = end


def _reparandum(doc: Any, before: Sequence[int], repair: int,
                after: Sequence[int] = ()) -> Optional[int]:
    """Return where the restated part starts: the last earlier word of the repair's kind.

    A repair that is a whole noun phrase of two or more words ("... back hatch, i mean roof
    box") restates the whole earlier noun phrase, so the start moves back over that phrase's
    own modifiers ("back"), not just its head noun.
    """
    first = doc[repair]
    again = _restated_noun(doc, before, repair)
    if again is not None:
        return again
    for n, k in enumerate(reversed(before)):
        token = doc[k]
        if token.lower_ == first.lower_:
            return k
        same = token.pos_ == first.pos_ or {token.pos_, first.pos_} <= _NOUNISH
        if same and first.pos_ in _ALIGNABLE:
            if token.pos_ in _NOUNISH and _phrase_length(doc, after, repair) > 1:
                earlier = before[:len(before) - n]
                return earlier[-_phrase_length(doc, earlier[::-1], earlier[-1], True)]
            return k
    return None


def _phrase_length(doc: Any, order: Sequence[int], start: int, backward: bool = False) -> int:
    """Return how many words of `order` from `start` on run as one noun phrase's content.

    A receptacle noun counts whatever the tagger made of it ("hall closet" tagged as a verb).
    """
    nouns = words()['receptacle_nouns']
    tail = list(order)[list(order).index(start):]
    run = 0
    for k in tail:
        if doc[k].pos_ not in _CONTENT and doc[k].lower_ not in nouns:
            break
        run += 1
    last = doc[tail[run - 1]] if run else None
    if not backward and run > 1 and last.pos_ not in _NOUNISH and last.lower_ not in nouns:
        return 1   # "blue and", not a noun phrase ending in its noun
    return max(run, 1)


def _restated_noun(doc: Any, before: Sequence[int], repair: int) -> Optional[int]:
    """Return the start of the earlier clause when the repair starts it again.

    "the knives go in the drawer i mean the knives should live in the top drawer": a repair
    whose subject is the earlier clause's subject (the same noun) restates that clause from
    its subject on, not from the last "the" before the marker.
    """
    subjects = {'nsubj', 'nsubjpass'}
    chunk = next((c for c in doc.noun_chunks if c.start == repair), None)
    if doc[repair].pos_ != 'DET' or chunk is None or chunk.root.dep_ not in subjects:
        return None
    lemma = chunk.root.lemma_.lower()
    earlier = [k for k in before if doc[k].lemma_.lower() == lemma and doc[k].dep_ in subjects]
    if not earlier:
        return None
    k = earlier[-1]
    kept = list(before)[:list(before).index(k)]
    while kept and doc[kept[-1]].pos_ in _CONTENT | {'DET'}:
        k = kept.pop()
    return k


def restarts(edit: Any, out: Normalized) -> None:
    """Drop a noun phrase the speaker starts again at once: "the noodles the instant noodles".

    Two noun phrases in a row, the second opening with a determiner and ending in the same
    noun, are one phrase said twice; the second, fuller one counts.
    """
    chunks = list(edit.doc.noun_chunks)
    for one, two in zip(chunks, chunks[1:]):
        if one.end != two.start or two[0].pos_ != 'DET' or not all(
                edit.alive[k] for k in range(one.start, two.end)):
            continue
        if one.root.lemma_.lower() == two.root.lemma_.lower() and len(two) > len(one):
            out.rewrites.append(Rewrite('self_repair', edit.drop(one.start, one.end),
                                        two.text))


def resumptive_pronouns(edit: Any, out: Normalized) -> None:
    """Drop a pronoun that takes up the things just named: "the yoga mats they go in ...".

    Spoken requests name the things, then start the clause with "they" or "it"; when the
    pronoun is the subject of a clause that places something and follows the things' noun
    right away, it is the same subject said twice.
    """
    doc = edit.doc
    verbs = words()['placement_verbs']
    for token in doc:
        k = token.i
        if token.lower_ not in {'they', 'it'} or token.dep_ not in {'nsubj', 'nsubjpass'} \
                or not edit.alive[k]:
            continue
        before = max((j for j in range(k) if edit.alive[j]), default=None)
        if before is None or doc[before].pos_ not in _NOUNISH:
            continue
        clause = [token.head] + list(token.head.conjuncts)
        if any(t.lemma_.lower() in verbs for c in clause for t in c.subtree if t.pos_ == 'VERB'):
            out.rewrites.append(Rewrite('repetition', edit.drop(k, k + 1)))
