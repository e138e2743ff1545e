"""The gemini and openai backends against a fake HTTP server on 127.0.0.1 (no real network)."""

import time

from fake_llm_server import FakeServer, chat_reply, dead_url
import pytest

from planner_pkg.core.backends import make_llm
from planner_pkg.core.llm import (
    AuthenticationError,
    LLMTimeoutError,
    MissingKeyError,
    RefusalError,
    ServerUnreachableError,
)


@pytest.fixture
def server():
    fake = FakeServer()
    yield fake
    fake.close()


def gemini_reply(text, reason='STOP'):
    return {'candidates': [{'content': {'role': 'model', 'parts': [{'text': text}]},
                            'finishReason': reason}]}


def completion_reply(text):
    return {'id': 'c2', 'object': 'text_completion', 'created': 0, 'model': 'm',
            'choices': [{'index': 0, 'text': text, 'finish_reason': 'stop', 'logprobs': None}]}


@pytest.fixture
def gemini_key(monkeypatch):
    monkeypatch.setenv('GEMINI_API_KEY', 'test-key')
    monkeypatch.delenv('GOOGLE_API_KEY', raising=False)


# ---------------------------------------------------------------------------- gemini
def test_gemini_sends_prompt_settings_and_key(server, gemini_key):
    server.reply(gemini_reply(' "shelf")\npick_and_place("cup", "sink")'))
    llm = make_llm('gemini', model='gemini-test', base_url=server.url, timeout=5)
    text = llm.generate('prompt text', stop=['\n'], max_tokens=64, temperature=0.0)
    assert text == ' "shelf")'
    path, headers, body = server.requests[0]
    assert 'models/gemini-test:generateContent' in path
    assert headers.get('x-goog-api-key') == 'test-key'
    assert body['contents'][0]['parts'][0]['text'] == 'prompt text'
    config = body['generationConfig']
    assert config['maxOutputTokens'] == 64 and config['stopSequences'] == ['\n']
    assert config['temperature'] == 0.0


def test_gemini_key_from_google_api_key(server, monkeypatch):
    monkeypatch.delenv('GEMINI_API_KEY', raising=False)
    monkeypatch.setenv('GOOGLE_API_KEY', 'other-key')
    server.reply(gemini_reply('ok'))
    assert make_llm('gemini', base_url=server.url).generate('x') == 'ok'
    assert server.requests[0][1].get('x-goog-api-key') == 'other-key'


def test_gemini_missing_key_is_one_clear_sentence(monkeypatch):
    monkeypatch.delenv('GEMINI_API_KEY', raising=False)
    monkeypatch.delenv('GOOGLE_API_KEY', raising=False)
    with pytest.raises(MissingKeyError, match='GEMINI_API_KEY'):
        make_llm('gemini')


def test_gemini_dead_server_is_unreachable(gemini_key):
    llm = make_llm('gemini', base_url=dead_url(), retries=2, backoff=0.01, timeout=2)
    with pytest.raises(ServerUnreachableError, match='cannot reach'):
        llm.generate('x')


def test_gemini_timeout(server, gemini_key):
    server.reply(gemini_reply('late'), delay=1.5)
    llm = make_llm('gemini', base_url=server.url, timeout=0.3, retries=1)
    started = time.monotonic()
    with pytest.raises(LLMTimeoutError, match='did not answer within'):
        llm.generate('x')
    assert time.monotonic() - started < 1.4


def test_gemini_retries_a_server_error_then_succeeds(server, gemini_key):
    server.reply({'error': {'code': 503, 'message': 'overloaded', 'status': 'UNAVAILABLE'}},
                 status=503)
    server.reply(gemini_reply('second time'))
    llm = make_llm('gemini', base_url=server.url, retries=3, backoff=0.01)
    assert llm.generate('x') == 'second time'
    assert len(server.requests) == 2


def test_gemini_bad_key_is_not_retried(server, gemini_key):
    for _ in range(3):
        server.reply({'error': {'code': 403, 'message': 'API key not valid',
                                'status': 'PERMISSION_DENIED'}}, status=403)
    llm = make_llm('gemini', base_url=server.url, retries=3, backoff=0.01)
    with pytest.raises(AuthenticationError, match='rejected the API key'):
        llm.generate('x')
    assert len(server.requests) == 1


@pytest.mark.parametrize('payload', [
    {'candidates': [{'content': {'role': 'model', 'parts': []}, 'finishReason': 'SAFETY'}]},
    {'promptFeedback': {'blockReason': 'SAFETY'}},
])
def test_gemini_refusal(server, gemini_key, payload):
    server.reply(payload)
    with pytest.raises(RefusalError):
        make_llm('gemini', base_url=server.url, retries=1).generate('x')


# ---------------------------------------------------------------------------- openai
def test_openai_chat_mode(server, monkeypatch):
    monkeypatch.setenv('MY_KEY', 'sk-local')
    server.reply(chat_reply('Plan:\npick_and_place("cup", "sink")\n\n# next'))
    llm = make_llm('openai', base_url=server.url + '/v1', model='llama3', api_key_env='MY_KEY')
    text = llm.generate('hello', stop=['\n\n'], max_tokens=99, temperature=0.0)
    assert text == 'Plan:\npick_and_place("cup", "sink")'
    path, headers, body = server.requests[0]
    assert path == '/v1/chat/completions'
    assert headers.get('authorization') == 'Bearer sk-local'
    assert body['model'] == 'llama3' and body['max_tokens'] == 99
    assert body['messages'] == [{'role': 'user', 'content': 'hello'}]


def test_openai_completion_mode_without_key_on_a_local_server(server, monkeypatch):
    monkeypatch.delenv('OPENAI_API_KEY', raising=False)
    server.reply(completion_reply(' "sink")'))
    llm = make_llm('openai', base_url=server.url + '/v1', model='m', mode='completion')
    assert llm.generate('pick_and_place("cup",') == ' "sink")'
    assert server.requests[0][0] == '/v1/completions'
    assert server.requests[0][2]['prompt'] == 'pick_and_place("cup",'


def test_openai_hosted_needs_a_key(monkeypatch):
    monkeypatch.delenv('OPENAI_API_KEY', raising=False)
    monkeypatch.delenv('OPENAI_BASE_URL', raising=False)
    with pytest.raises(MissingKeyError, match='OPENAI_API_KEY'):
        make_llm('openai', model='gpt-4o-mini')


def test_openai_dead_server(monkeypatch):
    llm = make_llm('openai', base_url=dead_url() + '/v1', model='m', retries=2, backoff=0.01)
    with pytest.raises(ServerUnreachableError):
        llm.generate('x')


def test_openai_timeout(server):
    server.reply(chat_reply('late'), delay=1.5)
    llm = make_llm('openai', base_url=server.url + '/v1', model='m', timeout=0.3, retries=1)
    with pytest.raises(LLMTimeoutError):
        llm.generate('x')


def test_openai_refusal(server):
    server.reply(chat_reply(None, refusal='I cannot help with that.'))
    with pytest.raises(RefusalError, match='cannot help'):
        make_llm('openai', base_url=server.url + '/v1', model='m').generate('x')


def test_openai_rate_limit_is_retried(server):
    server.reply({'error': {'message': 'slow down', 'type': 'rate_limit'}}, status=429)
    server.reply(chat_reply('fine'))
    llm = make_llm('openai', base_url=server.url + '/v1', model='m', retries=2, backoff=0.01)
    assert llm.generate('x') == 'fine'


def test_construction_needs_no_network(gemini_key):
    # nothing listens on these URLs; building the backends must not try them
    make_llm('gemini', base_url=dead_url())
    make_llm('openai', base_url=dead_url() + '/v1', model='m')
