"""References back in a request: to the place of other things, to where things are, by pronoun.

"go where the snacks go" is "the same place as the snacks"; with a receptacle right after the
things that receptacle is meant; "the rest stays on its shelf" and "same as before" ask for no
new place; "it" and "them" placed by a request name the thing before them. Steps on spaCy's
parse, with the lexicon's words.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence, Tuple

from planner_pkg.core.language.constructions import CLAUSE_BREAKS
from planner_pkg.core.language.normalize import Normalized, Rewrite, words

__all__ = ['bare_references', 'named_references', 'placed_pronouns', 'unchanged_places',
           'where_references']


def where_references(edit: Any, out: Normalized,
                     mentions: Sequence[Tuple[int, int]]) -> None:
    """Read "the oats go where the snacks go" as "... go in the same place as the snacks".

    A reference back by place: "where" after a placing verb or its object ("put the mugs
    where ..."; not after a receptacle, which it would describe: "the drawer where the spoons
    go"), then the things whose place it means
    and a placing verb, which is dropped. Every reader knows "the same place as the Y".
    """
    doc = edit.doc
    verbs = words()['placement_verbs']
    ends = {e for _, e in mentions}
    for k in range(1, len(doc) - 2):
        if not edit.alive[k] or edit.lower[k] != 'where':
            continue
        before = max((j for j in range(k) if edit.alive[j]), default=None)
        if before is None or before + 1 in ends:
            continue
        placed = edit.lemma[before] in verbs or doc[before].pos_ in {'NOUN', 'PROPN'} and any(
            edit.alive[j] and edit.lemma[j] in verbs and doc[j].pos_ == 'VERB'
            for j in range(before))
        if not placed:
            continue
        verb = next((j for j in range(k + 2, len(doc)) if edit.alive[j]
                     and edit.lemma[j] in verbs and doc[j].pos_ in {'VERB', 'AUX'}), None)
        if verb is None or not any(doc[j].pos_ in {'NOUN', 'PROPN'}
                                   for j in range(k + 1, verb)):
            continue
        said = doc[k:verb + 1].text
        edit.replace[k] = 'in the same place as'
        edit.drop(verb, verb + 1)
        things = ' '.join(doc[j].text for j in range(k + 1, verb) if edit.alive[j])
        out.rewrites.append(Rewrite('reference', said, f'in the same place as {things}'))


def named_references(edit: Any, out: Normalized,
                     mentions: Sequence[Tuple[int, int]]) -> None:
    """Drop a reference back that the request resolves itself, keeping the place it names.

    "the cord goes same place as the lights the storage bench" and "put the bowls where the
    plates go in the cabinet" name the place twice: by the things already there and by a
    receptacle right after them. The receptacle is what the request asks for, so the
    reference goes ("the cord goes in the storage bench"); a reference with no receptacle
    right after its things stays, for the readers to resolve against the preference.
    """
    doc = edit.doc
    starts = {s for s, _ in mentions}
    places = words()['target_prepositions']
    for k in range(len(doc)):
        found = _reference_at(edit, k)
        if found is None:
            continue
        start, after, prep = found
        live = [j for j in range(after, len(doc)) if edit.alive[j]]
        target = next((j for j in live if j in starts), None)
        if target is None:
            continue
        between = [j for j in live if j < target]
        while between and (edit.lower[between[-1]] in places or doc[between[-1]].pos_ == 'DET'):
            between.pop()
        if not between or not all(_names_things(edit, j) for j in between) or not any(
                doc[j].pos_ in {'NOUN', 'PROPN'} for j in between):
            continue
        said = ' '.join(doc[j].text for j in range(start, target) if edit.alive[j])
        has_prep = any(edit.lower[j] in places for j in live if between[-1] < j < target)
        edit.drop(start, between[-1] + 1)
        edit.replace.pop(start, None)
        if not has_prep:
            edit.insert_before[next(j for j in live if j > between[-1])] = prep
        out.rewrites.append(Rewrite('reference', said, doc[target:target + 1].text))


def _reference_at(edit: Any, k: int) -> Optional[Tuple[int, int, str]]:
    """Return (start, first word after, preposition) of a reference back starting at `k`."""
    if not edit.alive[k]:
        return None
    replaced = edit.replace.get(k, '')
    if replaced.endswith('same place as'):      # a "where the Y go" already rewritten
        return k, k + 1, replaced.split()[0]
    as_at = _same_as(edit, k, 3, live=True)
    if as_at is None:
        return None
    start, prep = k, 'in'
    back = [j for j in range(k) if edit.alive[j]]
    if back and edit.doc[back[-1]].pos_ == 'DET':
        start = back.pop()
    if back and edit.lower[back[-1]] in words()['target_prepositions']:
        start = back.pop()
        prep = edit.lower[start]
    return start, as_at + 1, prep


def _same_as(edit: Any, k: int, within: int, live: bool = False) -> Optional[int]:
    """Return where "as" is when word `k` is "same" and "as" is among the next `within` words.

    "(the) same as before", "the same place as the plates", "same spot as ..."; with `live`
    only words no earlier step dropped count.
    """
    if edit.lower[k] != 'same':
        return None
    return next((j for j in range(k + 1, min(k + 1 + within, len(edit.doc)))
                 if edit.lower[j] == 'as' and (edit.alive[j] or not live)), None)


def _names_things(edit: Any, j: int) -> bool:
    """Return True for a word of the things a reference names ("the string lights go").

    Any word but a clause break, a pronoun, an adverb or a preposition (the tagger often
    reads a plural noun as a verb); hesitations and discourse words are skipped over.
    """
    token, lower = edit.doc[j], edit.lower[j]
    if lower in words()['hesitations'] | words()['clause_openers']:
        return True
    return lower not in CLAUSE_BREAKS and not token.is_punct and token.pos_ not in {
        'PRON', 'ADV', 'ADP', 'SCONJ', 'AUX', 'PART'}


def unchanged_places(edit: Any, out: Normalized) -> None:
    """Drop a place that means where the things are now: "the rest stays on its shelf".

    "same as before", "same as usual", and a place owned by the things themselves ("on its
    shelf", "in their spot", not a scene's full name) ask for no new place; read as
    references or as receptacles they would move the things.
    """
    doc = edit.doc
    places = words()['target_prepositions']
    for k in range(len(doc) - 1):
        if not edit.alive[k]:
            continue
        token = doc[k]
        if token.tag_ == 'PRP$' and token.morph.get('Person') == ['3'] and k > 0 and \
                edit.lower[k - 1] in places and doc[k + 1].pos_ in {'NOUN', 'PROPN'} and \
                (k + 2 >= len(doc) or doc[k + 2].pos_ not in {'NOUN', 'PROPN'}):
            out.rewrites.append(Rewrite('reference', edit.drop(k - 1, k + 2)))
        else:
            as_at = _same_as(edit, k, 2)
            if as_at is None or as_at + 1 >= len(doc):
                continue
            when = doc[as_at + 1]
            then = doc[as_at + 2] if as_at + 2 < len(doc) else None
            if when.pos_ in {'ADV', 'ADP', 'SCONJ', 'ADJ'} and (
                    then is None or then.pos_ not in {'NOUN', 'PROPN'}
                    or then.lower_ in words()['social_words']):
                start = k - 1 if k > 0 and doc[k - 1].pos_ == 'DET' else k
                out.rewrites.append(Rewrite('reference', edit.drop(start, as_at + 2)))


def bare_references(edit: Any, out: Normalized) -> None:
    """Give "the apricots same place as the plums" the preposition a reader expects."""
    doc = edit.doc
    for k in range(1, len(doc) - 2):
        if not edit.alive[k] or _same_as(edit, k, 3) is None:
            continue
        before = max((j for j in range(k) if edit.alive[j]), default=None)
        # the end of the things' name ("the apricots", which the tagger may read as an
        # adjective), not a preposition, a determiner or a verb's helper
        if before is not None and doc[before].pos_ in {'NOUN', 'PROPN', 'ADJ', 'NUM'}:
            edit.insert_before[k] = 'in the'
            out.rewrites.append(Rewrite('reference', doc[k].text, 'in the same'))


def placed_pronouns(edit: Any, out: Normalized, mentions: Sequence[Tuple[int, int]]) -> None:
    """Name what "it" or "them" stands for when a request places it: "..., put it on the bench".

    The pronoun, the object of a placing verb with a receptacle after it, means the last noun
    phrase before it that names no receptacle and agrees in number ("the pineapple is too big
    for the bowl, put it on the counter" -> "put the pineapple on the counter"); "them" takes
    a whole coordination ("the newspapers and magazines"); "wash the cups and put them in the
    cabinet" is "put the cups in the cabinet". With no such phrase, or no receptacle after it
    ("put it back there"), it stays.
    """
    doc = edit.doc
    verbs = words()['placement_verbs']
    places = words()['receptacle_nouns']
    named = {k for s, e in mentions for k in range(s, e)}
    chunks = [c for c in doc.noun_chunks if c.root.pos_ in {'NOUN', 'PROPN'}
              and c.root.lemma_.lower() not in places
              and not any(k in named for k in range(c.start, c.end))
              and all(edit.alive[k] for k in range(c.start, c.end))]
    for token in doc:
        k = token.i
        if token.lower_ not in {'it', 'them'} or token.dep_ != 'dobj' or not edit.alive[k] \
                or edit.lemma[token.head.i] not in verbs or not _placed_after(edit, k, mentions):
            continue
        plural = token.lower_ == 'them'
        before = [c for c in chunks if c.end <= k
                  and (c.root.tag_ in {'NNS', 'NNPS'} or plural and c.root.dep_ == 'conj')
                  == plural]
        if not before:
            continue
        start, end = before[-1].start, before[-1].end
        first = before[-1].root
        while plural and first.dep_ == 'conj' and first.head.i < first.i:
            first = first.head
        start = min(start, next((c.start for c in chunks if c.root.i == first.i), start))
        edit.replace[k] = ' '.join(doc[j].text for j in range(start, end) if edit.alive[j])
        out.rewrites.append(Rewrite('reference', token.text, edit.replace[k]))
        # "wash the cups and put them in the cabinet": the first verb, one that places
        # nothing, only leads up to it (not "put the paper there, don't put it ...")
        verb = first.head
        between = [j for j in range(end, token.head.i) if edit.alive[j]]
        if first.dep_ == 'dobj' and token.head in verb.conjuncts and verb.i < token.head.i \
                and edit.lemma[verb.i] not in verbs \
                and all(doc[j].pos_ in {'CCONJ', 'ADV'} for j in between):
            out.rewrites.append(Rewrite('filler', edit.drop(verb.i, token.head.i)))


def _placed_after(edit: Any, k: int, mentions: Sequence[Tuple[int, int]]) -> bool:
    """Return True when a receptacle follows token `k` in its clause, after a preposition."""
    places = words()['target_prepositions']
    following = [j for j in range(k + 1, len(edit.doc)) if edit.alive[j]]
    for j in following:
        if edit.doc[j].text in {'.', ';', '!', '?'} or edit.lower[j] in {'and', 'but'}:
            return False
        if any(s == j for s, _ in mentions):
            return any(edit.lower[i] in places for i in following if i < j)
    return False
