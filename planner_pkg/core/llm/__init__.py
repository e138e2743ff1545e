"""LLM backends behind one small protocol, a persistent cache, and their errors.

`make_llm(name, **options)` builds a backend without touching the network; SDKs and model
weights load on the first call.
"""

from __future__ import annotations

from typing import Any, Callable, Dict

from planner_pkg.core.errors import (
    AuthenticationError,
    BackendUnavailableError,
    LLMConfigError,
    LLMError,
    LLMTimeoutError,
    MissingKeyError,
    NoRecordedReplyError,
    RateLimitedError,
    RefusalError,
    ServerError,
    ServerUnreachableError,
)
from planner_pkg.core.llm.base import LLM, can_score, with_retries
from planner_pkg.core.llm.cache import CachedLLM

__all__ = [
    'AuthenticationError', 'BackendUnavailableError', 'BACKENDS', 'CachedLLM', 'LLM',
    'LLMConfigError', 'LLMError', 'LLMTimeoutError', 'MissingKeyError', 'NoRecordedReplyError',
    'RateLimitedError', 'RefusalError', 'ServerError', 'ServerUnreachableError', 'can_score',
    'make_llm', 'with_retries',
]


def _gemini(**options: Any) -> LLM:
    from planner_pkg.core.llm.gemini import GeminiLLM
    return GeminiLLM(**options)


def _openai(**options: Any) -> LLM:
    from planner_pkg.core.llm.openai_backend import OpenAILLM
    return OpenAILLM(**options)


def _local(**options: Any) -> LLM:
    from planner_pkg.core.llm.local import LocalLLM
    return LocalLLM(**options)


def _scripted(**options: Any) -> LLM:
    from planner_pkg.core.llm.scripted import ScriptedLLM
    return ScriptedLLM(**options)


def _replay(**options: Any) -> LLM:
    from planner_pkg.core.llm.scripted import ReplayLLM
    return ReplayLLM(**options)


BACKENDS: Dict[str, Callable[..., LLM]] = {
    'gemini': _gemini, 'openai': _openai, 'local': _local, 'scripted': _scripted,
    'replay': _replay,
}


def make_llm(name: str, **options: Any) -> LLM:
    """Build the backend `name` ('gemini', 'openai', 'local', 'scripted', 'replay').

    `cache=<path>` wraps it in a `CachedLLM` (SQLite); the other options go to the backend
    (see each backend's constructor). Unknown options raise `LLMConfigError`.
    """
    cache = options.pop('cache', None)
    factory = BACKENDS.get(name)
    if factory is None:
        raise LLMConfigError(f'unknown LLM backend {name!r}; choose one of '
                             f'{", ".join(sorted(BACKENDS))}.')
    try:
        llm = factory(**options)
    except TypeError as exc:
        raise LLMConfigError(f'bad options for the {name} backend: {exc}.') from exc
    return CachedLLM(llm, cache) if cache else llm
