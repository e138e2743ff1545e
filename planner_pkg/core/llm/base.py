"""What every LLM backend shares: the `LLM` protocol (from core.protocols) and retries."""

from __future__ import annotations

from dataclasses import dataclass, field, fields
import hashlib
import logging
from typing import Any, Callable, Dict, Optional, Sequence, TypeVar

import tenacity

from planner_pkg.core.deadline import Deadline, current_deadline
from planner_pkg.core.errors import LLMError, LLMTimeoutError, PlanCancelled
from planner_pkg.core.protocols import LLM

__all__ = ['BackendOptions', 'can_score', 'LLM', 'prompt_digest', 'setting', 'truncate_at_stop',
           'with_retries']

LOG = logging.getLogger(__name__)

T = TypeVar('T')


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
                 max_backoff: float = 8.0, sleep: Optional[Callable[[float], None]] = None,
                 what: str = 'LLM call', deadline: Optional[Deadline] = None) -> T:
    """Run `call`, retrying transient `LLMError`s at most `attempts` times in all (tenacity).

    The wait doubles after each failure, starting at `backoff` seconds, capped at
    `max_backoff`. Permanent errors (missing key, refusal, ...) are raised at once. The
    `deadline` (default: the current one, see `planner_pkg.core.deadline`) bounds the whole:
    no try starts once it is cancelled or its time is up, no wait outlasts it, and a cancel
    during a wait ends the wait; a cancelled call raises `PlanCancelled`.
    """
    deadline = deadline or current_deadline()

    def out_of_time(state: tenacity.RetryCallState) -> bool:
        left = deadline.remaining()
        return deadline.cancelled() or (left is not None and left <= state.upcoming_sleep)

    def log_retry(state: tenacity.RetryCallState) -> None:
        LOG.warning('%s failed (%s); retry %d of %d in %.1f s', what,
                    state.outcome.exception() if state.outcome else '?',
                    state.attempt_number, attempts - 1, state.upcoming_sleep)

    def attempt() -> T:
        deadline.check()
        if deadline.expired():
            raise LLMTimeoutError(f'no time was left for {what}: {deadline.describe()} '
                                  'ran out.')
        return call()

    attempts = max(1, int(attempts))
    retrying = tenacity.Retrying(
        stop=tenacity.stop_after_attempt(attempts) | out_of_time,
        wait=tenacity.wait_exponential(multiplier=backoff, max=max_backoff),
        retry=tenacity.retry_if_exception(lambda e: isinstance(e, LLMError) and e.transient),
        sleep=sleep or deadline.sleep, before_sleep=log_retry, reraise=True)
    try:
        return retrying(attempt)
    except LLMError as exc:
        if deadline.cancelled():
            raise PlanCancelled('planning was cancelled') from exc
        raise


def setting(default: Any, help: str, choices: Sequence[str] = ()) -> Any:
    """Declare one backend setting: a dataclass field with the help the nodes and CLI show."""
    return field(default=default, metadata={'help': help, 'choices': tuple(choices)})


@dataclass
class BackendOptions:
    """The settings of one backend, named like the node parameters and planner-eval flags.

    A subclass per backend lives in that backend's module. Its fields are the settings the
    backend reads (an empty string or 0 means "the backend's default"); `create` builds the
    backend from constructor keywords and `build` from the settings.
    """

    @classmethod
    def create(cls, **kwargs: Any) -> LLM:
        """Build the backend from its constructor keywords."""
        raise NotImplementedError

    def kwargs(self) -> Dict[str, Any]:
        """Return the constructor keywords of the settings that are set."""
        return {f.name: getattr(self, f.name) for f in fields(self)
                if getattr(self, f.name) not in ('', None, 0, 0.0)
                or isinstance(getattr(self, f.name), bool)}

    def build(self) -> LLM:
        """Build the backend these settings describe (no network, no model load yet)."""
        return self.create(**self.kwargs())
