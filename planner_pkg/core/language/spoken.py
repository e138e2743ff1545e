"""The front end's steps that need the parse: repairs, openers, tags, numbers, chit-chat, lists.

Each step reads spaCy's tokens (part of speech, lemma, sentence) and marks tokens to drop or
to replace; the text is rebuilt once at the end from what is left, with spaCy's own spacing.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple

from planner_pkg.core.language.normalize import Normalized, Rewrite, words

_NOUNISH = {'NOUN', 'PROPN'}
_CLAUSAL = {'ccomp', 'advcl', 'conj', 'parataxis', 'dep', 'csubj', 'xcomp', 'punct', 'cc'}
# Parts of speech that make a run of words a sentence rather than a list of names.
_PLACE_PREPS = {'in', 'into', 'on', 'onto', 'inside', 'under', 'beside', 'behind', 'by', 'to',
                'next', 'near', 'above', 'below', 'with', 'at'}


class _Edit:
    """The doc's tokens, which are dropped, and what some are replaced by."""

    def __init__(self, doc: Any) -> None:
        self.doc = doc
        self.lower = [t.lower_ for t in doc]
        self.lemma = [t.lemma_.lower() for t in doc]
        self.alive = [True] * len(doc)
        self.sentences = _sentences(doc)
        self.replace: Dict[int, str] = {}
        self.insert_before: Dict[int, str] = {}
        self.names: List[Tuple[int, int]] = []   # spans replaced by a scene's name

    def words(self, start: int = 0, end: Optional[int] = None) -> List[int]:
        """Return the indices of live word tokens in [start, end)."""
        end = len(self.doc) if end is None else end
        return [i for i in range(start, end) if self.alive[i] and not self.doc[i].is_punct]

    def drop(self, start: int, end: int) -> str:
        """Drop tokens [start, end); return their text."""
        text = ' '.join(self.doc[i].text for i in range(start, end) if self.alive[i])
        for i in range(start, end):
            self.alive[i] = False
        return text

    def text(self) -> str:
        """Return the text of what is left."""
        parts = []
        for i, token in enumerate(self.doc):
            if i in self.insert_before:
                parts.append(self.insert_before[i] + ' ')
            if self.alive[i]:
                parts.append(self.replace.get(i, token.text) + token.whitespace_)
            elif parts and token.whitespace_ and not parts[-1].endswith(' '):
                parts.append(' ')
        return ''.join(parts)


def rewrite_parsed(doc: Any, out: Normalized, receptacles: Tuple[str, ...]) -> str:
    """Apply the parse-based steps to `doc`; record each in `out`; return the new text."""
    from planner_pkg.core.language.constructions import (
        directional_particles,
        fronted_places,
        not_corrections,
        receptacle_subjects,
        subordinate_asides,
        verbs_before_placing,
    )
    from planner_pkg.core.language.references import (
        bare_references,
        named_references,
        placed_pronouns,
        unchanged_places,
        where_references,
    )
    from planner_pkg.core.language.repairs import restarts, resumptive_pronouns, self_repairs
    from planner_pkg.core.language.telegraphic import run_on_placements, telegraphic

    edit = _Edit(doc)
    mentions = _receptacle_mentions(edit, receptacles)
    self_repairs(edit, out)
    restarts(edit, out)
    resumptive_pronouns(edit, out)
    directional_particles(edit, out)
    verbs_before_placing(edit, out)
    not_corrections(edit, out)
    _clause_openers(edit, out)
    _inner_likes(edit, out)
    _tag_questions(edit, out)
    _numbers(edit, out, receptacles)
    receptacle_subjects(edit, out, mentions)
    fronted_places(edit, out, mentions)
    where_references(edit, out, mentions)
    named_references(edit, out, mentions)
    unchanged_places(edit, out)
    bare_references(edit, out)
    placed_pronouns(edit, out, mentions)
    subordinate_asides(edit, out, mentions)
    _parentheticals(edit, out, mentions)
    _sign_offs(edit, out, mentions)
    _chit_chat(edit, out, mentions)
    telegraphic(edit, out, mentions)
    run_on_placements(edit, out, mentions)
    return edit.text()


# ------------------------------------------------------------------ openers and tags


def _clause_openers(edit: _Edit, out: Normalized) -> None:
    """Drop discourse words that open a clause ("so put ...", "like the cups go ...")."""
    doc = edit.doc
    openers = words()['clause_openers'] | words()['topic_shifts']
    for k in edit.words():
        if doc[k].lower_ not in openers or not _opens_clause(edit, k):
            continue
        if doc[k].lower_ in words()['topic_shifts']:   # "btw the cups ...", "anyway cups ..."
            out.rewrites.append(Rewrite('filler', edit.drop(k, k + 1)))
            continue
        nxt = next((j for j in range(k + 1, len(doc)) if edit.alive[j]), None)
        if nxt is None:
            continue
        follower = doc[nxt]
        # before a noun only when the tagger does not make it the noun's modifier ("so
        # vinegar cupboard ..." but not "right drawer for the cups")
        names = follower.pos_ in {'NOUN', 'PROPN'} and doc[k].pos_ in {'CCONJ', 'ADV', 'INTJ'} \
            and doc[k].dep_ not in {'amod', 'compound'}
        if (follower.is_punct or follower.lower_ in openers or names
                or follower.pos_ in {'VERB', 'AUX', 'DET', 'PRON', 'INTJ', 'CCONJ'}):
            out.rewrites.append(Rewrite('filler', edit.drop(k, k + 1)))


def _inner_likes(edit: _Edit, out: Normalized) -> None:
    """Drop a spoken "like" inside a phrase: "on the like bottom shelf", "in like the bin".

    After a determiner or a place preposition "like" can only be a filler ("things like
    books" and "i like the shelf" keep theirs).
    """
    doc = edit.doc
    places = words()['target_prepositions']
    live = edit.words()
    for n, k in enumerate(live[1:-1], start=1):
        before, after = doc[live[n - 1]], doc[live[n + 1]]
        if edit.lower[k] == 'like' and (before.pos_ == 'DET' or before.lower_ in places) \
                and after.pos_ in {'DET', 'ADJ', 'NOUN', 'PROPN', 'NUM'}:
            out.rewrites.append(Rewrite('filler', edit.drop(k, k + 1)))


def _opens_clause(edit: _Edit, k: int) -> bool:
    doc = edit.doc
    start = next(s for s, e in edit.sentences if s <= k < e)
    previous = [j for j in range(start, k) if edit.alive[j]]
    return not previous or doc[previous[-1]].is_punct or doc[previous[-1]].lower_ in {
        'and', 'but', 'then'}


def _tag_questions(edit: _Edit, out: Normalized) -> None:
    """Drop a tag that ends a sentence ("..., right?", "... okay") but not "on the right"."""
    doc = edit.doc
    for start, end in edit.sentences:
        live = edit.words(start, end)
        for tag in words()['tag_tokens']:
            if len(live) <= len(tag) + 1:
                continue
            tail = live[-len(tag):]
            if tuple(doc[k].lower_ for k in tail) != tag:
                continue
            if doc[live[-len(tag) - 1]].pos_ in {'DET', 'ADP'}:
                continue
            out.rewrites.append(Rewrite('tag_question', edit.drop(tail[0], tail[-1] + 1)))
            break


# ------------------------------------------------------------------ numbers


def _numbers(edit: _Edit, out: Normalized, receptacles: Tuple[str, ...]) -> None:
    """Spell a numbered receptacle the way the scene does ("bin one" -> "bin 1")."""
    doc = edit.doc
    for name in receptacles:
        for variant in _number_variants(name):
            size = len(variant)
            for k in range(len(doc) - size + 1):
                span = list(range(k, k + size))
                if not all(edit.alive[j] for j in span):
                    continue
                if tuple(doc[j].lower_ for j in span) != variant:
                    continue
                edit.drop(k + 1, k + size)
                edit.alive[k] = True
                edit.replace[k] = name
                edit.names.append((k, k + size))
                out.rewrites.append(Rewrite('number', ' '.join(variant), name))


def _number_variants(name: str) -> List[Tuple[str, ...]]:
    """Return other spellings of a numbered name: digits and words, 'number', ordinals."""
    data = words()
    to_digit = {w: str(n) for w, n in data['numbers'].items()}
    to_word = {v: w for w, v in to_digit.items()}
    ordinal = {str(n): w for w, n in data['ordinals'].items()}
    parts = name.lower().split()
    variants = []
    for k, part in enumerate(parts):
        digit = to_digit.get(part, part if part.isdigit() else None)
        if digit is None:
            continue
        head, tail = parts[:k], parts[k + 1:]
        for spelled in {digit, to_word.get(digit, digit)}:
            variants.append(tuple(head + [spelled] + tail))
            variants.append(tuple(head + ['number', spelled] + tail))
        if digit in ordinal and head:
            variants.append(tuple(head[:-1] + [ordinal[digit]] + head[-1:] + tail))
    return [v for v in dict.fromkeys(variants) if v != tuple(parts)]


# ------------------------------------------------------------------ chit-chat and lists


def _receptacle_mentions(edit: _Edit, receptacles: Tuple[str, ...]) -> List[Tuple[int, int]]:
    """Return [start, end) spans naming a receptacle: a scene name, or a place noun run."""
    doc, lower, lemma = edit.doc, edit.lower, edit.lemma
    names = sorted((tuple(r.lower().split()) for r in receptacles), key=len, reverse=True)
    heads = words()['receptacle_nouns']
    modifiers = words()['place_modifiers']
    spans, k = [], 0
    while k < len(doc):
        name = next((n for n in names if tuple(lower[k:k + len(n)]) == n
                     or tuple(lemma[k:k + len(n)]) == n), None)
        if name:
            spans.append((k, k + len(name)))
            k += len(name)
            continue
        if not names and lemma[k] in heads and doc[k].pos_ in _NOUNISH:
            start = k
            while start > 0 and lower[start - 1] in modifiers:
                start -= 1
            spans.append((start, k + 1))
        k += 1
    return spans


def _sentences(doc: Any) -> List[Tuple[int, int]]:
    """Return sentence spans: cut after . ! ? and where the topic shifts ("..., anyway").

    Punctuation, not the parser, decides: speech comes without it and is one sentence.
    """
    spans, start = [], 0
    for k, token in enumerate(doc):
        if token.lower_ in words()['topic_shifts'] and k > start:
            spans.append((start, k))
            start = k
        elif token.text in {'.', '!', '?'} and k + 1 < len(doc):
            spans.append((start, k + 1))
            start = k + 1
    spans.append((start, len(doc)))
    return [(s, e) for s, e in spans if e > s]


def _asks(edit: _Edit, span: Tuple[int, int], mentions: Sequence[Tuple[int, int]]) -> bool:
    """Return True when the sentence asks for a placement.

    That is a placing verb with a place (a receptacle, or a preposition of place: "take my
    meds" and "how's the day going" place nothing), a receptacle with no other verb ("the
    fruit should be in the bowl", "books shelf"), or an arrow.
    """
    doc = edit.doc
    verbs = words()['placement_verbs']
    live = edit.words(*span)
    if '->' in doc[span[0]:span[1]].text:
        return True
    names_place = any(span[0] <= s < span[1] for s, _ in mentions)
    places = names_place or any(doc[k].lower_ in _PLACE_PREPS for k in live)
    if places and any(edit.lemma[k] in verbs for k in live):
        return True
    social = words()['social_words']
    # a "verb" right before a receptacle is the item of a telegraphic list ("grains top
    # shelf"), as the tagger reads plurals there
    before_place = {s - 1 for s, _ in mentions}
    other_verb = any(doc[k].pos_ == 'VERB' and edit.lemma[k] not in verbs
                     and edit.lemma[k] != 'be' and doc[k].lower_ not in social
                     and k not in before_place for k in live)
    return names_place and not other_verb


def _parentheticals(edit: _Edit, out: Normalized,
                    mentions: Sequence[Tuple[int, int]]) -> None:
    """Drop a parenthesis that says something else ("(the bottles keep tipping over lol)").

    One that names a place or has no verb of its own stays: "(apples, pears)" lists examples.
    """
    doc = edit.doc
    opened = None
    for k, token in enumerate(doc):
        if token.text == '(':
            opened = k
        elif token.text == ')' and opened is not None:
            span, opened = (opened, k + 1), None
            if not _asks(edit, span, mentions) and _has_verb(edit, span) and not any(
                    span[0] <= s < span[1] for s, _ in mentions):
                out.rewrites.append(Rewrite('chit_chat', edit.drop(*span)))


def _sign_offs(edit: _Edit, out: Normalized, mentions: Sequence[Tuple[int, int]]) -> None:
    """Drop a sign-off after a sentence's last receptacle ("..., thanks you are the best").

    It is two or more words, each a social word or a form of "be"; one "please" stays.
    """
    social = words()['social_words']
    for start, end in edit.sentences:
        ends = [e for s, e in mentions if start <= s < end and edit.alive[s]]
        if not ends:
            continue
        tail = edit.words(max(ends), end)
        if len(tail) >= 2 and all(edit.doc[k].lower_ in social or edit.lemma[k] == 'be'
                                  for k in tail):
            out.rewrites.append(Rewrite('chit_chat', edit.drop(tail[0], tail[-1] + 1)))


def _chit_chat(edit: _Edit, out: Normalized, mentions: Sequence[Tuple[int, int]]) -> None:
    """Drop whole sentences that ask for nothing, when another sentence does ask."""
    spans = edit.sentences
    asking = [_asks(edit, span, mentions) for span in spans]
    if len(spans) < 2 or not any(asking):
        return
    social = words()['social_words']
    verbs = words()['placement_verbs']
    for i, (span, asks) in enumerate(zip(spans, asking)):
        live = edit.words(*span)
        has_verb = any(edit.doc[k].pos_ in {'VERB', 'AUX'} for k in live)
        only_social = all(edit.doc[k].lower_ in social for k in live)
        # "Where should the umbrellas go? In the stand.": the question names what the answer
        # places, so it stays with the answer
        asked = any(edit.lemma[k] in verbs for k in live) and i + 1 < len(spans) \
            and asking[i + 1] and not _has_verb(edit, spans[i + 1])
        if not asks and not asked and (has_verb or only_social):
            out.rewrites.append(Rewrite('chit_chat', edit.drop(*span)))
        elif asks:
            _trim_asides(edit, out, span, mentions)


def _clause_edge(verb: Any, pick) -> int:
    """Return the first (pick=min) or last (max) token of the verb's own clause.

    That is the verb with its subject, objects and modifiers, without clauses hung on it.
    """
    edges = [verb.i] + [pick(c.left_edge.i, c.right_edge.i) for c in verb.children
                        if c.dep_ not in _CLAUSAL]
    return pick(edges)


def _has_verb(edit: _Edit, span: Tuple[int, int]) -> bool:
    return any(edit.doc[k].pos_ in {'VERB', 'AUX'} for k in edit.words(*span))


def _trim_asides(edit: _Edit, out: Normalized, span: Tuple[int, int],
                 mentions: Sequence[Tuple[int, int]]) -> None:
    """Drop a clause before or after the request that places nothing.

    "the traffic was killing me, can you put ..." keeps "can you put ...".
    """
    doc = edit.doc
    verbs = words()['placement_verbs']
    heads = [k for k in edit.words(*span) if edit.lemma[k] in verbs
             and doc[k].pos_ in {'VERB', 'AUX'}]
    if not heads:
        return
    left = max(span[0], min(_clause_edge(doc[k], min) for k in heads))
    right = min(span[1], max(_clause_edge(doc[k], max) for k in heads) + 1)
    for start, end in ((span[0], left), (right, span[1])):
        live = edit.words(start, end)
        named = any(start <= s < end for s, _ in mentions)
        aside_verb = any(doc[k].pos_ == 'VERB' and edit.lemma[k] not in verbs
                         for k in live)
        if live and aside_verb and not named and '->' not in doc[start:end].text:
            out.rewrites.append(Rewrite('chit_chat', edit.drop(start, end)))
