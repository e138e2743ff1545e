"""What every LLM backend shares: the `LLM` protocol (from core.protocols) and retries."""

from __future__ import annotations

from dataclasses import dataclass, field, fields
import hashlib
import logging
import time
from typing import Any, Callable, Dict, List, Optional, Sequence, TypeVar

from planner_pkg.core.errors import LLMError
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
