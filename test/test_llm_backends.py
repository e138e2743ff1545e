"""Scripted, replay and cached backends, the factory, and the retry policy."""

import json

import pytest

from planner_pkg.core.backends import make_llm
from planner_pkg.core.data import dataset_path
from planner_pkg.core.llm import (
    CachedLLM,
    LLMConfigError,
    LLMError,
    LLMTimeoutError,
    MissingKeyError,
    NoRecordedReplyError,
    ServerUnreachableError,
    can_score,
    with_retries,
)
from planner_pkg.core.llm.base import truncate_at_stop


def test_scripted_rules_exact_prompts_and_cycles(tmp_path):
    path = tmp_path / 'replies.yml'
    path.write_text(
        "prompts:\n  'exact prompt': 'exact reply'\n"
        "rules:\n"
        "  - endswith: 'pick_and_place(\"cup\",'\n    reply: ' \"sink\")'\n"
        "  - regex: 'Summary: .*toys'\n    replies: ['one', 'two']\n"
        "  - contains: 'fruit'\n    reply: 'fruit reply'\n")
    llm = make_llm('scripted', path=str(path))
    assert llm.generate('exact prompt') == 'exact reply'
    assert llm.generate('x\npick_and_place("cup",') == ' "sink")'
    assert [llm.generate('# Summary: put toys away') for _ in range(3)] == ['one', 'two', 'one']
    assert llm.generate('some fruit here') == 'fruit reply'
    assert len(llm.calls) == 6
    with pytest.raises(NoRecordedReplyError, match='no reply for prompt'):
        llm.generate('nothing matches this')


def test_scripted_json_default_stop_and_reply_fn(tmp_path):
    path = tmp_path / 'replies.json'
    path.write_text(json.dumps({'default': 'first line\nsecond line'}))
    llm = make_llm('scripted', path=str(path))
    assert llm.generate('anything', stop=['\n']) == 'first line'
    fn = make_llm('scripted', reply_fn=lambda p: p.upper() if p.startswith('a') else None,
                  default='fallback')
    assert fn.generate('abc') == 'ABC' and fn.generate('xyz') == 'fallback'


@pytest.mark.parametrize('content, message', [
    ('rules: [{reply: x}]', "needs 'contains'"),
    ('rules: [{contains: a}]', "needs 'reply'"),
    ('rules: [{regex: "(", reply: x}]', 'bad regex'),
    ('- just a list', 'must hold a mapping'),
    ('key: [unclosed', 'not valid'),
])
def test_scripted_bad_files_say_what_is_wrong(tmp_path, content, message):
    path = tmp_path / 'bad.yml'
    path.write_text(content)
    with pytest.raises(LLMConfigError, match=message):
        make_llm('scripted', path=str(path))


def test_replay_looks_up_recorded_prompts_exactly():
    llm = make_llm('replay', path=dataset_path('davinci'))
    records = json.load(open(dataset_path('davinci'), encoding='utf-8'))
    assert len(records) == 821 and llm.model == 'text-davinci-003'
    first = records[0]
    assert llm.generate(first['prompt']) == first['completion']
    assert first['prompt'] in llm
    with pytest.raises(NoRecordedReplyError, match='no recorded reply'):
        llm.generate(first['prompt'] + ' changed')


def test_replay_mapping_file_and_missing_file(tmp_path):
    path = tmp_path / 'rec.yml'
    path.write_text("'p1': 'r1'\n")
    assert make_llm('replay', path=str(path)).generate('p1') == 'r1'
    with pytest.raises(LLMConfigError, match='does not exist'):
        make_llm('replay', path=str(tmp_path / 'none.json'))


def test_cache_answers_repeats_from_disk(tmp_path):
    db = str(tmp_path / 'cache.sqlite')
    inner = make_llm('scripted', rules=[{'contains': 'q', 'replies': ['a1', 'a2', 'a3']}])
    cached = CachedLLM(inner, db)
    assert cached.generate('q') == 'a1'
    assert cached.generate('q') == 'a1'          # cached, the scripted cycle did not move
    assert cached.generate('q', max_tokens=5) == 'a2'   # other parameters, other key
    assert (cached.hits, cached.misses) == (1, 2)
    cached.close()
    again = CachedLLM(make_llm('scripted', default='never asked'), db)
    # same backend name and model as before: the rerun costs no call
    assert again.generate('q') == 'a1' and again.misses == 0


def test_cache_keeps_samples_apart(tmp_path):
    db = str(tmp_path / 'c.sqlite')
    inner = make_llm('scripted', rules=[{'contains': 'q', 'replies': ['s1', 's2']}])
    first = CachedLLM(inner, db)
    assert [first.generate('q', temperature=0.7) for _ in range(2)] == ['s1', 's2']
    rerun = CachedLLM(make_llm('scripted', default='x'), db)
    assert [rerun.generate('q', temperature=0.7) for _ in range(2)] == ['s1', 's2']
    assert rerun.misses == 0


def test_cache_via_factory_and_score_passthrough(tmp_path):
    llm = make_llm('scripted', default='r', cache=str(tmp_path / 'x.sqlite'),
                   scores=lambda p, cs: [float(len(c)) for c in cs])
    assert isinstance(llm, CachedLLM) and can_score(llm)
    assert llm.score('p', ['a', 'abc']) == [1.0, 3.0]
    assert not can_score(CachedLLM(make_llm('replay'), str(tmp_path / 'y.sqlite')))


def test_factory_errors():
    with pytest.raises(LLMConfigError, match='unknown planner backend'):
        make_llm('nope')
    with pytest.raises(LLMConfigError, match='bad options'):
        make_llm('scripted', colour='blue')
    with pytest.raises(LLMConfigError, match='mode must be'):
        make_llm('openai', base_url='http://127.0.0.1:9/v1', mode='poetry')
    assert issubclass(MissingKeyError, LLMError)


def test_retries_are_bounded_with_backoff():
    waits = []
    calls = []

    def flaky():
        calls.append(1)
        raise ServerUnreachableError('cannot reach the test server.')

    with pytest.raises(ServerUnreachableError):
        with_retries(flaky, attempts=4, backoff=0.5, max_backoff=1.5, sleep=waits.append)
    assert len(calls) == 4 and waits == [0.5, 1.0, 1.5]


def test_retries_recover_and_skip_permanent_errors():
    outcomes = [LLMTimeoutError('slow.'), 'ok']

    def once():
        item = outcomes.pop(0)
        if isinstance(item, Exception):
            raise item
        return item

    assert with_retries(once, attempts=3, sleep=lambda s: None) == 'ok'
    calls = []

    def permanent():
        calls.append(1)
        raise MissingKeyError('set the key.')

    with pytest.raises(MissingKeyError):
        with_retries(permanent, attempts=5, sleep=lambda s: None)
    assert len(calls) == 1


def test_truncate_at_stop_uses_the_earliest_stop():
    assert truncate_at_stop('a.b\nc', ['\n', '.']) == 'a'
    assert truncate_at_stop('abc', None) == 'abc'
