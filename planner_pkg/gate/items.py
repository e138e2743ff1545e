"""Items of the gate's request parser: the categories of objects a request places.

`make_item` turns the words of a clause into an `Item` (its canonical stems, head noun and
modifiers), dropping filler, a leading placement verb and a modal 'can'.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import FrozenSet, List, Optional, Sequence, Tuple

from planner_pkg.gate.text import Lexicon, fold, stem
from planner_pkg.gate.words import (
    DETERMINERS,
    EVERYTHING,
    FILLER,
    FILLER_STEMS,
    GENERIC_HEAD,
    MODAL_SUBJECTS,
    OBJECT_VERBS,
    PRO_FORMS,
    PRONOUNS,
    RELATIVE,
    VERBS,
)


@dataclass(frozen=True)
class Item:
    """A category of objects: its words, canonical stems, head noun and modifiers."""

    words: Tuple[str, ...]
    canon: Tuple[str, ...]
    head: str
    mods: FrozenSet[str]
    head_word: str = ''
    # Built from a clause that names no receptacle and is shaped like an aside (a condition or a
    # copula: "if that makes sense", "that would be ace"): may be chit-chat, not objects.
    aside: bool = field(default=False, compare=False)

    @property
    def text(self) -> str:
        """Return the item's words as a phrase (what gets embedded)."""
        return ' '.join(self.words)

    @property
    def key(self) -> FrozenSet[str]:
        """Return the canonical content of the item, order-free."""
        return self.mods | {self.head}


def _modal_can(raw: Sequence[str], i: int) -> bool:
    """Return True when raw[i] is the modal 'can' (not the noun, as in "the cans")."""
    if raw[i] != 'can':
        return False
    after = raw[i + 1] if i + 1 < len(raw) else ''
    if all(w in FILLER for w in raw[:i]) and after in DETERMINERS | PRONOUNS:
        return True   # a question: "Can the toys go in the bin?"
    return after in VERBS or (i > 0 and raw[i - 1] in MODAL_SUBJECTS)


def make_item(words: Sequence[str], lexicon: Lexicon) -> Optional[Item]:
    """Build an item from raw category words, or None when only filler is left."""
    raw = [w for w in words if w.isalnum()]
    raw = [w for i, w in enumerate(raw) if not _modal_can(raw, i)]
    cut = next((i for i, w in enumerate(raw) if w in RELATIVE and i > 0), len(raw))
    verb = max((i for i, w in enumerate(raw[:cut]) if w in OBJECT_VERBS and i > 0), default=-1)
    if verb > 0 and any(w not in FILLER for w in raw[verb + 1:cut]):
        raw, cut = raw[verb + 1:], cut - verb - 1
    parts = []
    for part in (raw[:cut], raw[cut:]):
        folded = fold([stem(w) for w in part], lexicon.synonyms, lexicon.max_phrase)
        parts.append([w for w in folded if w not in FILLER_STEMS])
    pre, post = parts
    content = [w for w in raw if w not in FILLER]
    if not pre and any(w in EVERYTHING for w in raw[:cut]):
        pre = [GENERIC_HEAD]   # "anything heavy", "everything that is fragile"
    if not pre and not post:
        return None
    if 'of' in raw[:cut] and pre:
        head = pre[-1]
    else:
        head = pre[-1] if pre else post[-1]
    mods = [w for w in pre + post if w != head]
    if head != GENERIC_HEAD:
        mods = [w for w in mods if w != GENERIC_HEAD]
    head_side = raw[:cut] if pre else raw[cut:]
    head_word = next((w for w in reversed(head_side) if w not in FILLER), head)
    return Item(tuple(content), tuple(pre + post), head, frozenset(mods), head_word)


def resolve_ones(items: List[Item], previous: Optional[Sequence[Item]],
                 lexicon: Lexicon) -> List[Item]:
    """Replace "one"/"ones" in `items` by the head word of the previous clause's last item."""
    if not previous:
        return items
    out = []
    for item in items:
        if PRO_FORMS.intersection(item.words):
            head = previous[-1].head_word or 'item'
            words = [head if w in PRO_FORMS else w for w in item.words]
            out.append(make_item(words, lexicon) or item)
        else:
            out.append(item)
    return out
