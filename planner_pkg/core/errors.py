"""Errors of the planning core: cancellation, and one class per LLM backend failure.

Every message is one sentence a user can act on; nodes put it on `/planner_status` as is.
"""

from __future__ import annotations

import threading
from typing import Optional


class PlanCancelled(Exception):
    """Planning was cancelled (a newer preference arrived, or the call timed out)."""


def check_cancel(cancel: Optional[threading.Event]) -> None:
    """Raise `PlanCancelled` when `cancel` is set (planners call it between their steps)."""
    if cancel is not None and cancel.is_set():
        raise PlanCancelled('planning was cancelled')


class LLMError(RuntimeError):
    """Base class of every backend failure; the message is one sentence a user can act on."""

    transient = False


class LLMConfigError(LLMError):
    """A backend was asked for with options it cannot work with."""


class BackendUnavailableError(LLMError):
    """The SDK or the model files a backend needs are not installed."""


class MissingKeyError(LLMError):
    """The API key environment variable a backend needs is not set."""


class AuthenticationError(LLMError):
    """The server rejected the API key."""


class ServerUnreachableError(LLMError):
    """The server could not be reached (connection refused, DNS, network down)."""

    transient = True


class LLMTimeoutError(LLMError):
    """The server did not answer within the timeout."""

    transient = True


class RateLimitedError(LLMError):
    """The server asked us to slow down (HTTP 429)."""

    transient = True


class ServerError(LLMError):
    """The server failed while answering (HTTP 5xx)."""

    transient = True


class MalformedReplyError(LLMError):
    """The server answered, but not in its API's format (a body that is not JSON, no choices)."""


class RefusalError(LLMError):
    """The model refused to answer (safety block, content filter, empty reply)."""


class NoRecordedReplyError(LLMError):
    """A replay or scripted backend has no reply recorded for the prompt."""
