"""Weights of the offline planner and the embedded texts of one plan.

`Options` holds the general settings of the `embedding` planner; `Context` holds the MiniLM
vectors of every text one plan compares (encoded in one batch by `encode`) and caches the fit
of an object to a category phrase.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, Sequence, Tuple

import numpy as np


@dataclass
class Options:
    """Weights of the offline planner (general settings, not per-dataset)."""

    other_margin: float = 0.08     # "other X" yields this much to a specific rule
    else_score: float = 0.25       # score of an "everything else" rule
    non_weight: float = 1.0        # how hard "non-X" pushes away objects like X
    else_margin: float = 0.1       # "everything else" beats an object's mean fit by this
    missing_text: float = 0.15     # text score of a receptacle the text never names
    example_weight: float = 1.0    # weight of the example evidence against the text
    centroid_share: float = 0.7    # example score = (1 - s) * nearest + s * centroid
    attribute_weight: float = 0.5  # weight of an attribute axis between rival rules
    cue_strength: float = 1.0      # affinity of an explicit cue word in an object's name
    attribute_scale: float = 8.0   # scale of embedding affinity to a pole description
    lone_cue: float = 0.1          # bonus of a cue word for a rule's only attribute
    restate_threshold: float = 0.72  # update category this close to an old one restates it
    cover_margin: float = 0.0      # a new rule takes an object that fits it this much better
    cover_floor: float = 0.25      # ... and at least this well
    named_near: float = 0.75       # objects this close to a named example go with it
    name_prior: float = 0.1        # weight of receptacle-name similarity (commonsense)
    member_weight: float = 0.7     # share of a category's typical members in an object's fit
    member_top: int = 2            # the fit to members is the mean of the k closest members
    object_template: str = 'a {}, a kind of household item'  # an object, against a category
    category_template: str = 'a kind of {}'  # how a category phrase is embedded
    modifier_members: bool = False  # "disposable dinnerware": members carry the modifier
    profile_weight: float = 0.5    # share of concept-profile likeness in the example evidence
    example_attribute: float = 0.15  # weight of an attribute that sets example groups apart
    reference_floor: float = 0.5   # "same place as the Y": an earlier rule this close to Y
    non_floor: float = 0.45        # "anything that isn't X" leaves objects that fit X this well
    same_kind: float = 0.9         # an update rule this close to an old one names the same kind
    pole_doubt: float = 0.3        # a narrower update's attribute rejects objects leaning away


@dataclass
class Context:
    """Embeddings of every text one plan needs, encoded in one batch."""

    vectors: Dict[str, np.ndarray] = field(default_factory=dict)
    options: Options = field(default_factory=Options)
    members: Dict[str, Tuple[str, ...]] = field(default_factory=dict)
    _fits: Dict[Tuple[str, str], float] = field(default_factory=dict)

    def sim(self, a: str, b: str) -> float:
        """Return the cosine of two embedded texts."""
        return float(self.vectors[a] @ self.vectors[b])

    def fit(self, o: str, phrase: str) -> float:
        """Return how well object `o` belongs to the category `phrase`."""
        key = (o, phrase)
        if key not in self._fits:
            opt = self.options
            base = self.sim(opt.object_template.format(o), opt.category_template.format(phrase))
            members = self.members.get(phrase)
            if members and opt.member_weight:
                sims = np.sort([self.sim(o, m) for m in members])[::-1]
                near = float(np.mean(sims[:max(1, opt.member_top)]))
                base = (1 - opt.member_weight) * base + opt.member_weight * near
            self._fits[key] = base
        return self._fits[key]


def encode(embedder, texts: Sequence[str], chunk: int = 64) -> np.ndarray:
    """Encode `texts` in chunks of similar length (less padding, several times faster)."""
    order = sorted(range(len(texts)), key=lambda k: (len(texts[k]), texts[k]))
    out = np.zeros((len(texts), embedder.dim), dtype=np.float32)
    for start in range(0, len(order), chunk):
        part = order[start:start + chunk]
        out[part] = embedder.encode([texts[k] for k in part])
    return out
