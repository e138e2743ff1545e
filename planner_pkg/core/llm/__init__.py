"""LLM backends behind one small protocol, a persistent cache, and their errors.

Each backend module holds its LLM class and its settings (`BackendOptions`); the registry
that names them is `planner_pkg.core.backends` (`make_llm`, `llm_from_settings`). SDKs and
model weights load on the first call.
"""

from __future__ import annotations

from planner_pkg.core.errors import (
    AuthenticationError,
    BackendUnavailableError,
    LLMConfigError,
    LLMError,
    LLMTimeoutError,
    MalformedReplyError,
    MissingKeyError,
    NoRecordedReplyError,
    RateLimitedError,
    RefusalError,
    ServerError,
    ServerUnreachableError,
)
from planner_pkg.core.llm.base import LLM, BackendOptions, can_score, with_retries
from planner_pkg.core.llm.cache import CachedLLM

__all__ = [
    'AuthenticationError', 'BackendOptions', 'BackendUnavailableError', 'CachedLLM', 'LLM',
    'LLMConfigError', 'LLMError', 'LLMTimeoutError', 'MalformedReplyError', 'MissingKeyError',
    'NoRecordedReplyError', 'RateLimitedError', 'RefusalError', 'ServerError',
    'ServerUnreachableError', 'can_score', 'with_retries',
]
