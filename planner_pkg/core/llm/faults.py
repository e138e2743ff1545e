"""What went wrong with an HTTP backend, as one `LLMError` sentence naming it.

The SDKs (openai, google-genai) raise many exception types; these helpers turn them into the
error classes of `planner_pkg.core.errors`, each with its own wording: connection refused,
host not found, no answer within the call's timeout or before the deadline, a body that is
not JSON, and the HTTP statuses (401/403 a rejected key, 404, 429, 5xx).
"""

from __future__ import annotations

import socket
from typing import Iterator, Optional

from planner_pkg.core.deadline import Deadline
from planner_pkg.core.errors import (
    AuthenticationError,
    LLMError,
    LLMTimeoutError,
    MalformedReplyError,
    RateLimitedError,
    ServerError,
    ServerUnreachableError,
)

__all__ = ['not_json', 'status_error', 'translate', 'transport_error']

_TIMEOUTS = {'TimeoutException', 'ReadTimeout', 'ConnectTimeout', 'WriteTimeout', 'PoolTimeout',
             'TimeoutError', 'APITimeoutError'}
_TRANSPORT = {'ConnectError', 'NetworkError', 'ConnectionError', 'APIConnectionError',
              'RemoteProtocolError', 'TransportError'}


def _chain(exc: BaseException) -> Iterator[BaseException]:
    seen = set()
    while exc is not None and id(exc) not in seen:
        seen.add(id(exc))
        yield exc
        exc = exc.__cause__ or exc.__context__


def _names(exc: BaseException) -> set:
    return {cls.__name__ for cls in type(exc).__mro__}


def timeout_error(where: str, timeout: float, deadline: Optional[Deadline] = None,
                  limited: bool = False) -> LLMTimeoutError:
    """Return the sentence for a try that got no answer in time."""
    if limited and deadline is not None:
        return LLMTimeoutError(f'{where} did not answer before {deadline.describe()} ran out.')
    return LLMTimeoutError(f'{where} did not answer within {timeout:g} s (the timeout of '
                           'one call).')


def transport_error(exc: BaseException, where: str, timeout: float,
                    deadline: Optional[Deadline] = None,
                    limited: bool = False) -> Optional[LLMError]:
    """Translate a transport exception (httpx, the SDKs) into an `LLMError`, or return None.

    `limited` says the try's timeout was the time left of `deadline`, not `timeout`.
    """
    chain = list(_chain(exc))
    if any(_names(e) & _TIMEOUTS for e in chain):
        return timeout_error(where, timeout, deadline, limited)
    if any(isinstance(e, ConnectionRefusedError) for e in chain):
        return ServerUnreachableError(f'cannot reach {where}: connection refused (is the '
                                      'server running?).')
    if any(isinstance(e, socket.gaierror) for e in chain):
        return ServerUnreachableError(f'cannot reach {where}: its host name does not '
                                      'resolve.')
    if any(_names(e) & _TRANSPORT for e in chain):
        detail = ' '.join(str(chain[-1]).split())[:200]
        return ServerUnreachableError(f'cannot reach {where} ({detail}).')
    if any('JSONDecodeError' in _names(e) for e in chain):
        return not_json(where)
    return None


def not_json(where: str, body: str = '', content_type: str = '') -> MalformedReplyError:
    """Return the sentence for an answer whose body is not JSON."""
    shown = ' '.join(body.split())[:80]
    what = f' ({content_type or "no content type"}: {shown!r})' if body else ''
    return MalformedReplyError(f'{where} answered with a body that is not JSON{what}; is '
                               'the URL an API endpoint?')


def status_error(code: Optional[int], where: str, message: object) -> LLMError:
    """Translate an HTTP error status from a server into an `LLMError`."""
    text = ' '.join(str(message).split())[:200]
    if code in (401, 403):
        return AuthenticationError(f'{where} rejected the API key (HTTP {code}): {text}')
    if code == 404:
        return LLMError(f'{where} has no such model or endpoint (HTTP 404): {text}')
    if code == 429:
        return RateLimitedError(f'{where} is rate limiting us (HTTP 429): {text}')
    if code in (408, 504):
        return LLMTimeoutError(f'{where} timed out (HTTP {code}): {text}')
    if code is not None and code >= 500:
        return ServerError(f'{where} failed (HTTP {code}): {text}')
    return LLMError(f'{where} refused the request (HTTP {code}): {text}')


def translate(exc: BaseException, where: str, timeout: float, code: Optional[int],
              message: object, deadline: Optional[Deadline] = None,
              limited: bool = False) -> LLMError:
    """Translate any SDK exception: transport first, then the HTTP status `code`, else as is."""
    if isinstance(exc, LLMError):
        return exc
    error = transport_error(exc, where, timeout, deadline, limited)
    if error is not None:
        return error
    if isinstance(code, int):
        return status_error(code, where, message)
    return LLMError(f'{where} call failed: {type(exc).__name__}: {exc}')
