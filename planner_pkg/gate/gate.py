"""The semantic gate: decide if a request is new (replan), a rephrasing, or rejected."""

from __future__ import annotations

from dataclasses import dataclass, field
import logging
import threading
import time
from typing import Callable, Dict, Iterable, List, Optional, Sequence, Tuple

import numpy as np

from planner_pkg.core.types import Preference, merge_texts
from planner_pkg.gate.compare import Comparison, compare, holds, overridden
from planner_pkg.gate.config import SAFETY_FILE, GateConfig, default_config, find_config
from planner_pkg.gate.hygiene import check_text
from planner_pkg.gate.language import guess_language
from planner_pkg.gate.language import warm_up as warm_up_language
from planner_pkg.gate.ratelimit import RateLimiter
from planner_pkg.gate.reading import Request, read_request
from planner_pkg.gate.safety import SafetyPolicy, Violation
from planner_pkg.gate.scene_check import describe, judged_phrases, missing_receptacles
from planner_pkg.gate.text import load_lexicon, strip_controls

LOG = logging.getLogger(__name__)

NEW, REPHRASE, REJECTED = 'new', 'rephrase', 'rejected'
_MAX_VECTORS = 20000


@dataclass
class GateResult:
    """A gate decision with the evidence it used."""

    decision: str          # 'new', 'rephrase' or 'rejected'
    reason: str            # 'new_assignment', 'same_assignments', 'same_text', 'no_history',
    #                        'empty', 'too_long', 'not_text', 'invalid_utf8', 'instruction_like',
    #                        'unsupported_language', 'unsafe', 'unknown_receptacle',
    #                        'rate_limited'
    similarity: float      # best raw cosine against the history texts
    matched: str           # the earlier text it rephrases ('' if none)
    text: str              # cleaned text (control characters stripped)
    flags: List[str] = field(default_factory=list)   # e.g. ['instruction_like']
    detail: str = ''       # why: 'swapped', 'negation', a safety rule, ...; for the input
    #                        refusals one sentence (the language seen, the scene's receptacles)


class _Vectors:
    """Sentence vectors fetched in batches: look-ups record misses, `fetch` encodes them."""

    def __init__(self, embedder) -> None:
        self._embedder = embedder
        self._vectors: Dict[str, np.ndarray] = {}
        self.missing: set = set()

    def fetch(self, texts: Iterable[str] = ()) -> None:
        """Encode the recorded misses plus `texts` in one batch."""
        wanted = sorted(t for t in self.missing | set(texts) if t not in self._vectors)
        self.missing = set()
        if not wanted:
            return
        if len(self._vectors) + len(wanted) > _MAX_VECTORS:
            self._vectors.clear()
        for text, vector in zip(wanted, self._embedder.encode(wanted)):
            self._vectors[text] = vector

    def __call__(self, a: str, b: str) -> float:
        """Return cos(a, b), or 0.0 and a recorded miss when a vector is not fetched yet."""
        va, vb = self._vectors.get(a), self._vectors.get(b)
        if va is None or vb is None:
            self.missing.update(t for t, v in ((a, va), (b, vb)) if v is None)
            return 0.0
        return float(np.dot(va, vb))


def _set_torch_threads(count: int) -> None:
    import torch

    if torch.get_num_threads() != count:
        LOG.info('gate: torch intra-op threads %d -> %d', torch.get_num_threads(), count)
        torch.set_num_threads(count)


class SemanticGate:
    """Decide whether a request is new, a rephrasing of an accepted text, or rejected."""

    def __init__(self, config: Optional[GateConfig] = None, embedder=None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.config = config or default_config()
        if self.config.torch_threads > 0:
            _set_torch_threads(self.config.torch_threads)
        if embedder is None:
            from planner_pkg.core.embeddings import shared_embedder
            embedder = shared_embedder()
        self.embedder = embedder
        self.lexicon = load_lexicon(self.config.lexicon or None)
        self._vocabulary = tuple(sorted(self.lexicon.receptacle_nouns | {
            w for key in list(self.lexicon.receptacle_synonyms) + list(self.lexicon.synonyms)
            for w in key}))
        self.limiter = RateLimiter(self.config.rate_limit, self.config.rate_window, clock)
        self.policy: Optional[SafetyPolicy] = None
        if self.config.safety:
            path = self.config.safety_policy or find_config(SAFETY_FILE)
            if not path:
                raise FileNotFoundError(f'safety policy {SAFETY_FILE} not found; set '
                                        'safety_policy in the gate config or safety: false')
            self.policy = SafetyPolicy.from_yaml(path)
        self._vectors = _Vectors(embedder)
        self._lock = threading.Lock()   # the vector store's miss set is per decision

    def warm_up(self) -> None:
        """Run the model and the parser once so the first real request is not slow."""
        text = 'Put the books on the shelf and the toys in the box.'
        vocabulary = self.policy.vocabulary() if self.policy is not None else []
        with self._lock:
            self._vectors.fetch([text] + vocabulary)
        self._parse(text, ())  # loads the English pipeline too
        warm_up_language()

    def prepare_scene(self, objects: Sequence[str], receptacles: Sequence[str]) -> None:
        """Encode the scene's names ahead, on another thread: requests name them."""
        self._encode_ahead(list(objects) + list(receptacles))

    def _encode_ahead(self, texts: Sequence[str]) -> None:
        ahead = getattr(self.embedder, 'encode_ahead', None)
        if ahead is not None:   # an embedder without it encodes when asked
            ahead(texts)

    # -- input checks -------------------------------------------------------------------
    def _check_input(self, text: object) -> Tuple[Optional[GateResult], str, List[str]]:
        if not isinstance(text, str):
            return GateResult(REJECTED, 'not_text', 0.0, '', '', []), '', []
        if not self.limiter.allow():
            cleaned = strip_controls(text)[:self.config.max_chars]
            return GateResult(REJECTED, 'rate_limited', 0.0, '', cleaned, []), cleaned, []
        checked = check_text(text, self.config.max_chars)
        if checked.reason:
            if checked.reason == 'instruction_like':
                LOG.warning('instruction-like request refused: %s', checked.detail)
            return (GateResult(REJECTED, checked.reason, 0.0, '', checked.text, checked.flags,
                               checked.detail), checked.text, checked.flags)
        return None, checked.text, checked.flags

    def _check_language(self, text: str, receptacles: Sequence[str],
                        flags: List[str]) -> Optional[GateResult]:
        """Refuse a request in a language the gate is not configured to accept."""
        accepted = self.config.accept_languages
        if '*' in accepted:
            return None
        guess = guess_language(text, tuple(receptacles) + self._vocabulary)
        if guess.code in accepted or guess.english:
            return None
        return GateResult(REJECTED, 'unsupported_language', 0.0, '', text,
                          flags + [f'language_{guess.code}'],
                          f'this reads as {guess.name} ({guess.code}); the offline gate and '
                          'planner read English only (gate config accept_languages lets an LLM '
                          'backend take other languages)')

    def _check_safety(self, request: Request) -> Optional[Violation]:
        """Apply the safety policy; head nouns it has no list for are scored with MiniLM."""
        heads = self.policy.heads(request)
        if not heads:
            return self.policy.check(request)
        with self._lock:
            self._vectors.fetch(heads + self.policy.vocabulary())
            return self.policy.check(request, self._vectors)

    def _check_scene(self, request: Request, receptacles: Sequence[str], text: str,
                     read: str, flags: List[str]) -> Optional[GateResult]:
        """Refuse a request that names a receptacle of a kind the scene does not have."""
        phrases = judged_phrases(request, self.lexicon)
        if not phrases or not receptacles:
            return None
        with self._lock:
            self._vectors.fetch(list(phrases) + list(receptacles))
            missing = missing_receptacles(phrases, receptacles, self.lexicon, self._vectors,
                                          self.config.scene_receptacle_threshold, read)
        if not missing:
            return None
        return GateResult(REJECTED, 'unknown_receptacle', 0.0, '', text, flags,
                          describe(missing, receptacles))

    @staticmethod
    def history_texts(preference: Preference) -> List[str]:
        """Return the accepted texts to compare against: the history, then the merged text.

        The merged text is left out when it only joins the history (`merge_texts`): it says
        nothing its parts do not, and embedding that ever-growing string cost every decision.
        """
        texts: List[str] = []
        merged = [] if preference.text == merge_texts(preference.history) else [preference.text]
        for text in list(preference.history) + merged:
            text = strip_controls(text or '')
            if text and text not in texts:
                texts.append(text)
        return texts

    def _parse(self, text: str, receptacles: Sequence[str]) -> Request:
        return read_request(text, receptacles, self.lexicon)

    # -- decisions ----------------------------------------------------------------------
    def decide(self, text: str, preference: Preference,
               receptacles: Sequence[str] = ()) -> GateResult:
        """Return `new`, `rephrase` (with the matched text) or `rejected` (with a reason)."""
        rejected, cleaned, flags = self._check_input(text)
        if rejected is not None:
            return rejected
        # Most requests read as they were typed: their text's vector, needed once the text is
        # read, is encoded on another core meanwhile (the traced encoder runs without the GIL).
        self._encode_ahead([cleaned])
        receptacles = tuple(receptacles)
        rejected = self._check_language(cleaned, receptacles, flags)
        if rejected is not None:
            return rejected
        history = self.history_texts(preference)
        old_parses = [self._parse(h, receptacles) for h in history]
        # The places the conversation has named are places too ("the cup is where ...").
        known = tuple(dict.fromkeys(list(receptacles) + [
            a.receptacle_text for p in old_parses for a in p.assignments]))
        request = self._parse(cleaned, known)
        parsed = request.parsed
        flags = flags + [f'rewrote_{kind}' for kind in parsed.kinds]
        if not parsed.plain.strip(' .,!?'):
            return GateResult(REJECTED, 'empty', 0.0, '', cleaned, flags,
                              'nothing is asked once fillers and chit-chat are set aside')
        read = [p.parsed.plain for p in old_parses]
        if self.policy is not None:
            violation = self._check_safety(request)
            if violation is not None:
                LOG.info('unsafe request rejected (%s)', violation.rule)
                return GateResult(REJECTED, 'unsafe', 0.0, '', cleaned, flags, violation.rule)
        rejected = self._check_scene(request, receptacles, cleaned, parsed.plain, flags)
        if rejected is not None:
            return rejected
        if not history:
            return GateResult(NEW, 'no_history', 0.0, '', cleaned, flags)
        accepted = {strip_controls(h or '') for h in preference.history or [preference.text]}
        accepted_count = sum(1 for h in history if h in accepted)
        with self._lock:
            comparisons, cosines = self._compare_all(old_parses, request, parsed.plain, read,
                                                     receptacles, accepted_count)
        best = int(np.argmax(cosines))
        same = [i for i, c in enumerate(comparisons) if c.same]
        if same:
            pick = max(same, key=lambda i: cosines[i])
            reason = 'same_assignments' if comparisons[pick].structural else 'same_text'
            return GateResult(REPHRASE, reason, cosines[best], history[pick], cleaned, flags,
                              comparisons[pick].detail)
        return GateResult(NEW, 'new_assignment', cosines[best], '', cleaned, flags,
                          comparisons[best].detail)

    def _compare_all(self, old_parses: Sequence[Request], request: Request, cleaned: str,
                     history: Sequence[str], receptacles: Sequence[str], accepted: int = 0
                     ) -> Tuple[List[Comparison], List[float]]:
        """Compare with every history text; all vectors needed are fetched in one batch.

        The first `accepted` texts are the accepted requests, oldest first: a match with one
        of them that a later one overrode is a change back (`overridden`), not a rephrasing.
        """
        th = self.config.thresholds
        sim = self._vectors
        sim.missing = set()
        # The accepted texts' phrases were fetched when they were decided: fetch the new
        # request's now, so the first round usually finds every vector it looks up (each
        # round compares with the whole history; the loop below still fetches what is left).
        sim.fetch([cleaned] + [t for a in request.assignments
                               for t in [a.receptacle_text] + [i.text for i in a.items]]
                  + [i.text for i in request.loose])
        for _ in range(4):
            cosines = [sim(cleaned, h) for h in history]
            out = []
            for parse, cosine in zip(old_parses, cosines):
                result = compare(parse, request, sim, th, self.lexicon, receptacles)
                if result is None:
                    same = cosine >= th.text
                    result = Comparison(same, 'similar_text' if same else 'different_text',
                                        structural=False)
                out.append(result)
            for i, result in enumerate(out[:accepted]):
                if result.same and overridden(request, old_parses[i + 1:accepted], sim, th,
                                              self.lexicon, receptacles):
                    out[i] = Comparison(False, 'overridden')
            relied = holds(request, old_parses[:accepted], sim, th, self.lexicon, receptacles) \
                if accepted and not any(r.same for r in out) else None
            if relied is not None:
                out[relied] = Comparison(True, 'effective_rules')
            if not sim.missing:
                return out, cosines
            sim.fetch()
        return out, cosines

    def baseline(self, text: str, preference: Preference) -> GateResult:
        """Return the paper's decision: a rephrasing when raw cosine >= baseline_threshold."""
        cleaned = strip_controls(text) if isinstance(text, str) else ''
        history = self.history_texts(preference)
        if not cleaned or not history:
            return GateResult(NEW, 'no_history', 0.0, '', cleaned, [])
        with self._lock:
            self._vectors.fetch([cleaned] + history)
            cosines = [self._vectors(cleaned, h) for h in history]
        best = int(np.argmax(cosines))
        if cosines[best] >= self.config.baseline_threshold:
            return GateResult(REPHRASE, 'cosine', cosines[best], history[best], cleaned, [])
        return GateResult(NEW, 'cosine', cosines[best], '', cleaned, [])
