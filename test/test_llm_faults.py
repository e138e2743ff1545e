"""Backend faults name what happened, and a deadline bounds a whole call, retries included.

The openai backend against `fake_llm_server` (hanging, refusing, not JSON, 401, 404, 429,
500), the retry loop with a fake clock, and the `Deadline` itself. Bounds on elapsed time are
generous (they prove a deadline is honoured, not how fast); exact figures are in the report.
"""

import threading
import time

from fake_llm_server import FakeServer, chat_reply, dead_url
import pytest

from planner_pkg.core.backends import make_llm
from planner_pkg.core.deadline import Deadline, current_deadline, deadline_scope
from planner_pkg.core.errors import (
    AuthenticationError,
    LLMError,
    LLMTimeoutError,
    MalformedReplyError,
    PlanCancelled,
    RateLimitedError,
    RefusalError,
    ServerError,
    ServerUnreachableError,
)
from planner_pkg.core.llm.base import with_retries

# A bound no honoured 2-second deadline comes near, and every retry schedule below exceeds.
GENEROUS = 20.0


class FakeClock:
    """A clock that moves only when the test (or a fake sleep) moves it."""

    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.now += seconds


@pytest.fixture
def server():
    fake = FakeServer()
    yield fake
    fake.close()


def openai(url, **options):
    options.setdefault('model', 'm')
    return make_llm('openai', base_url=url + '/v1', **options)


# ------------------------------------------------------------------------ the deadline
def test_a_deadline_bounds_each_try_and_says_which_setting_gave_it():
    clock = FakeClock()
    deadline = Deadline.after(5.0, clock=clock)
    assert deadline.remaining() == 5.0 and deadline.bound(60.0) == 5.0
    assert deadline.limits(60.0) and not deadline.limits(2.0)
    clock.now += 4.0
    assert deadline.bound(60.0) == pytest.approx(1.0) and not deadline.expired()
    clock.now += 2.0
    assert deadline.remaining() == 0.0 and deadline.expired()
    assert deadline.describe() == 'the 5 s plan_timeout'
    unbounded = Deadline.after(0.0)
    assert unbounded.remaining() is None and unbounded.bound(60.0) == 60.0
    assert not unbounded.expired()


def test_a_deadline_scope_is_per_thread_and_restored():
    cancel = threading.Event()
    outer = Deadline.after(30.0, cancel)
    seen = []
    with deadline_scope(outer):
        assert current_deadline() is outer
        worker = threading.Thread(target=lambda: seen.append(current_deadline()))
        worker.start()
        worker.join()
        other = threading.Event()
        assert current_deadline().with_cancel(other) is outer  # keeps its own event
    assert seen[0].at is None  # another thread does not inherit it
    assert current_deadline().at is None
    bound = current_deadline().with_cancel(cancel)
    assert bound.cancel is cancel and bound.at is None


# ------------------------------------------------------------------------ the retry loop
def test_retries_stop_when_the_next_wait_would_pass_the_deadline():
    clock = FakeClock()
    deadline = Deadline.after(5.0, clock=clock)
    calls = []

    def failing():
        calls.append(clock.now)
        clock.now += 1.0  # each try takes a second
        raise ServerError('the test server failed (HTTP 500): boom')

    with pytest.raises(ServerError):
        with_retries(failing, attempts=10, backoff=1.0, max_backoff=8.0, sleep=clock.sleep,
                     deadline=deadline)
    # tries at 100, 102 (after 1 s), 105 would need 4 s of wait at 103: past the deadline
    assert calls == [100.0, 102.0]
    assert clock.now <= 105.0


def test_no_try_starts_once_the_deadline_is_spent():
    clock = FakeClock()
    deadline = Deadline.after(1.0, clock=clock)
    clock.now += 2.0
    calls = []
    with pytest.raises(LLMTimeoutError, match='no time was left .* 1 s plan_timeout ran out'):
        with_retries(lambda: calls.append(1), deadline=deadline, sleep=clock.sleep,
                     what='openai m')
    assert calls == []


def test_a_cancel_during_the_backoff_ends_the_wait_and_the_retries():
    cancel = threading.Event()
    calls = []

    def failing():
        calls.append(1)
        cancel.set()  # a newer preference arrives while this try fails
        raise ServerUnreachableError('cannot reach the test server.')

    started = time.monotonic()
    with pytest.raises(PlanCancelled):
        with_retries(failing, attempts=5, backoff=60.0, deadline=Deadline(cancel=cancel))
    assert calls == [1]
    assert time.monotonic() - started < GENEROUS  # the 60 s backoff was not slept


# ------------------------------------------------------------------------ against a server
def test_a_hanging_server_is_given_up_at_the_deadline_not_after_three_timeouts(server):
    llm = openai(server.url, timeout=60.0, retries=3, backoff=1.0)
    server.reply(chat_reply('warm'))  # the SDK loads lazily: not on the 2 s deadline's time
    assert llm.generate('x') == 'warm'
    server.default = (200, 'hang', '', 0.0)
    started = time.monotonic()
    with deadline_scope(Deadline.after(2.0)):
        with pytest.raises(LLMTimeoutError, match='did not answer before the 2 s plan_timeout'):
            llm.generate('x')
    assert time.monotonic() - started < GENEROUS
    assert len(server.requests) == 2  # the try used the whole deadline: none after it


def test_a_cancelled_call_makes_no_further_tries(server):
    server.default = (500, {'error': {'message': 'overloaded'}}, 'application/json', 0.0)
    cancel = threading.Event()
    llm = openai(server.url, retries=5, backoff=30.0)
    errors = []

    def run():
        with deadline_scope(Deadline(cancel=cancel)):
            try:
                llm.generate('x')
            except BaseException as exc:  # noqa: BLE001 - the test inspects it
                errors.append(exc)

    worker = threading.Thread(target=run)
    worker.start()
    assert server.wait_for_requests(1)
    cancel.set()
    worker.join(GENEROUS)
    assert not worker.is_alive()
    assert isinstance(errors[0], PlanCancelled)
    assert len(server.requests) == 1


def test_the_per_call_timeout_still_applies_without_a_deadline(server):
    server.hang()
    llm = openai(server.url, timeout=0.5, retries=1)
    with pytest.raises(LLMTimeoutError, match=r'within 0.5 s \(the timeout of one call\)'):
        llm.generate('x')


@pytest.mark.parametrize('body, content_type', [
    (b'<html><body>Please log in to the proxy</body></html>', 'text/html'),
    (b'{"choices": [', 'application/json'),
])
def test_a_200_whose_body_is_not_json_says_so(server, body, content_type):
    server.reply(body, content_type=content_type)
    with pytest.raises(MalformedReplyError, match='not JSON') as caught:
        openai(server.url, retries=3).generate('x')
    assert not isinstance(caught.value, RefusalError)
    assert 'no choice' not in str(caught.value)
    assert len(server.requests) == 1  # not retried: a wrong URL stays wrong


def test_json_without_choices_is_malformed_not_a_refusal(server):
    server.reply({'result': 'ok'})
    with pytest.raises(MalformedReplyError, match='"choices"'):
        openai(server.url).generate('x')


@pytest.mark.parametrize('status, error, words, tries', [
    (401, AuthenticationError, 'rejected the API key (HTTP 401)', 1),
    (403, AuthenticationError, 'rejected the API key (HTTP 403)', 1),
    (404, LLMError, 'no such model or endpoint (HTTP 404)', 1),
    (429, RateLimitedError, 'rate limiting us (HTTP 429)', 2),
    (500, ServerError, 'failed (HTTP 500)', 2),
    (503, ServerError, 'failed (HTTP 503)', 2),
])
def test_each_http_status_has_its_own_sentence(server, status, error, words, tries):
    server.default = (status, {'error': {'message': 'from the test'}}, 'application/json', 0.0)
    with pytest.raises(error) as caught:
        openai(server.url, retries=2, backoff=0.01).generate('x')
    assert words in str(caught.value) and 'from the test' in str(caught.value)
    assert len(server.requests) == tries  # transient ones retried, the others not


def test_a_refused_connection_says_connection_refused():
    with pytest.raises(ServerUnreachableError, match='connection refused'):
        openai(dead_url(), retries=2, backoff=0.01).generate('x')


def test_an_unknown_host_says_it_does_not_resolve():
    with pytest.raises(ServerUnreachableError, match='does not resolve'):
        openai('http://no-such-host.invalid', retries=1).generate('x')


def test_the_gemini_backend_says_not_json_too(server, monkeypatch):
    monkeypatch.setenv('GEMINI_API_KEY', 'test-key')
    server.reply(b'<html>maintenance</html>', content_type='text/html')
    with pytest.raises(MalformedReplyError, match='not JSON'):
        make_llm('gemini', base_url=server.url, retries=1).generate('x')


def test_a_good_reply_after_a_server_error_within_the_deadline(server):
    server.reply({'error': {'message': 'busy'}}, status=503)
    server.reply(chat_reply('fine'))
    with deadline_scope(Deadline.after(30.0)):
        assert openai(server.url, retries=3, backoff=0.01).generate('x') == 'fine'
