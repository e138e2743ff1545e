"""The small protocol every LLM backend implements, and the retry helper they share."""

from __future__ import annotations

import hashlib
import logging
import time
from typing import Callable, List, Optional, Protocol, Sequence, TypeVar, runtime_checkable

from planner_pkg.core.llm.errors import LLMError

LOG = logging.getLogger(__name__)

T = TypeVar('T')


@runtime_checkable
class LLM(Protocol):
    """Generate text for a prompt; `score` is optional (see `can_score`)."""

    name: str
    model: str

    def generate(self, prompt: str, stop: Optional[Sequence[str]] = None,
                 max_tokens: int = 256, temperature: float = 0.0) -> str:
        """Return the completion of `prompt` (without the prompt)."""
        ...


def can_score(llm: object) -> bool:
    """Return True when `llm` offers `score(prompt, continuations)`."""
    return callable(getattr(llm, 'score', None))


def prompt_digest(prompt: str) -> str:
    """Return a short stable digest of a prompt, for logs that must not carry the prompt."""
    return hashlib.sha256(prompt.encode('utf-8')).hexdigest()[:12]


def truncate_at_stop(text: str, stop: Optional[Sequence[str]]) -> str:
    """Cut `text` at the first occurrence of any stop sequence (the stop itself excluded)."""
    if not stop:
        return text
    cut = len(text)
    for s in stop:
        if s:
            at = text.find(s)
            if at != -1:
                cut = min(cut, at)
    return text[:cut]


def with_retries(call: Callable[[], T], attempts: int = 3, backoff: float = 0.5,
                 max_backoff: float = 8.0, sleep: Callable[[float], None] = time.sleep,
                 what: str = 'LLM call') -> T:
    """Run `call`, retrying transient `LLMError`s at most `attempts` times in all.

    The wait doubles after each failure, starting at `backoff` seconds, capped at
    `max_backoff`. Permanent errors (missing key, refusal, ...) are raised at once.
    """
    attempts = max(1, int(attempts))
    errors: List[LLMError] = []
    delay = backoff
    for attempt in range(1, attempts + 1):
        try:
            return call()
        except LLMError as exc:
            if not exc.transient or attempt == attempts:
                raise
            errors.append(exc)
            LOG.warning('%s failed (%s); retry %d of %d in %.1f s',
                        what, exc, attempt, attempts - 1, delay)
            sleep(delay)
            delay = min(max_backoff, delay * 2)
    raise AssertionError('unreachable')  # pragma: no cover
