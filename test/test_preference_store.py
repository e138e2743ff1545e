"""The gate's durable pieces without ROS: the preference store and the work queue."""

from __future__ import annotations

import threading

import pytest

from planner_pkg.core.types import Placement, Preference, PreferenceRule
from planner_pkg.runtime.preference_store import PreferenceStore
from planner_pkg.runtime.state import DISABLED
from planner_pkg.runtime.work_queue import WorkQueue

SUMMARY = 'Put the toys in the storage box and the fruit on the coffee table.'
EXAMPLES = [Placement('toy train', 'storage box'), Placement('pear', 'coffee table')]


def summary() -> Preference:
    return Preference(SUMMARY, revision=0, source='summary', history=[SUMMARY],
                      examples=list(EXAMPLES))


def accept(store: PreferenceStore, text: str) -> Preference:
    nxt = store.latest().with_update(text)
    nxt.rules = [PreferenceRule(nxt.revision, text, text, ('toys',), 'shelf')]
    store.record(nxt, 'request', text)
    return nxt


def test_history_rules_and_examples_survive_a_reopen(tmp_path):
    store = PreferenceStore.open(str(tmp_path))
    store.remember_summary(summary())
    store.record(summary(), 'summary', SUMMARY)
    accept(store, 'Toys on the shelf.')
    last = accept(store, 'Books on the table.')
    store.db.close()

    again = PreferenceStore.open(str(tmp_path))
    restored = again.latest()
    assert restored == last
    assert restored.history == [SUMMARY, 'Toys on the shelf.', 'Books on the table.']
    assert restored.examples == EXAMPLES and restored.rules == last.rules
    assert [(e.revision, e.kind) for e in again.entries()] == \
        [(0, 'summary'), (1, 'request'), (2, 'request')]
    assert again.summary().text == SUMMARY and again.summary().examples == EXAMPLES


def test_revisions_only_grow_and_kinds_are_known(tmp_path):
    store = PreferenceStore.open(str(tmp_path))
    store.record(summary(), 'summary', SUMMARY)
    accept(store, 'Toys on the shelf.')
    with pytest.raises(ValueError, match='not newer'):
        store.record(summary(), 'summary', SUMMARY)
    with pytest.raises(ValueError, match='unknown revision kind'):
        store.record(Preference('x', revision=9, history=['x']), 'deleted', 'x')
    assert store.revision() == 1 and len(store.entries()) == 2


def test_a_forget_is_a_new_revision_and_restoring_starts_from_it(tmp_path):
    store = PreferenceStore.open(str(tmp_path))
    store.record(summary(), 'summary', SUMMARY)
    accept(store, 'Toys on the shelf.')
    store.record(Preference(SUMMARY, revision=2, source='summary', history=[SUMMARY],
                            examples=list(EXAMPLES)), 'forget', SUMMARY)
    accept(store, 'Fruit in the bowl.')
    restored = PreferenceStore.open(str(tmp_path)).latest()
    assert restored.revision == 3 and restored.history == [SUMMARY, 'Fruit in the bowl.']
    kinds = [e.kind for e in PreferenceStore.open(str(tmp_path)).entries()]
    assert kinds == ['summary', 'request', 'forget', 'request']


def test_an_adopted_revision_keeps_its_own_history(tmp_path):
    store = PreferenceStore.open(str(tmp_path))
    store.record(summary(), 'summary', SUMMARY)
    other = Preference('A. Then the user said: B', revision=7, source='feedback',
                       history=['A', 'B'])
    store.record(other, 'adopted', 'B')
    assert PreferenceStore.open(str(tmp_path)).latest() == other


def test_disabled_persistence_keeps_nothing():
    store = PreferenceStore.open(DISABLED)
    store.record(summary(), 'summary', SUMMARY)
    assert store.path == ':memory:'
    assert PreferenceStore.open(DISABLED).latest() is None


def test_the_queue_holds_items_until_prepared_then_handles_them_in_order():
    release, handled, done = threading.Event(), [], threading.Event()

    def handle(item: int) -> None:
        handled.append(item)
        if item == 4:
            done.set()

    queue = WorkQueue(handle, capacity=3, prepare=release.wait)
    queue.start()
    assert [queue.submit(i) for i in range(4)] == [True, True, True, False]
    assert not queue.ready.is_set() and handled == [] and queue.pending() == 3
    release.set()
    assert queue.ready.wait(10)
    assert queue.submit(4)
    assert done.wait(10)
    assert handled == [0, 1, 2, 4]
    assert queue.stop() == []
    assert not queue.submit(5), 'a stopped queue takes nothing'


def test_a_failing_item_does_not_stop_the_worker():
    handled, done = [], threading.Event()

    def handle(item: int) -> None:
        if item == 0:
            raise RuntimeError('bad item')
        handled.append(item)
        done.set()

    queue = WorkQueue(handle, capacity=5)
    queue.start()
    queue.submit(0)
    queue.submit(1)
    assert done.wait(10) and handled == [1]
    queue.stop()


def test_stop_returns_what_was_never_handled():
    loading, handled = threading.Event(), []
    queue = WorkQueue(handled.append, capacity=5, prepare=loading.wait)
    queue.start()
    queue.submit('a')
    queue.submit('b')
    assert queue.stop(timeout=0.2) == ['a', 'b']   # still preparing: nothing was handled
    loading.set()
    queue._thread.join(10)
    assert handled == [] and not queue._thread.is_alive()
    with pytest.raises(ValueError, match='at least 1'):
        WorkQueue(lambda item: None, capacity=0)
