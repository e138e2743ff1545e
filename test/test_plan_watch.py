"""PlanWatch and RequestIds (pure): what became of a preference revision; unique, ordered ids."""

from __future__ import annotations

import threading

from planner_pkg.runtime.plan_watch import FAILED, PLANNED, TIMEOUT, PlanWatch
from planner_pkg.runtime.request_ids import RequestIds


def test_a_plan_for_the_revision_or_a_newer_one_is_the_outcome():
    watch = PlanWatch()
    assert watch.outcome(2) is None
    watch.saw_plan(4, 1)                      # an older preference's plan does not count
    assert watch.outcome(2) is None
    watch.saw_plan(5, 3)
    outcome = watch.outcome(2)
    assert (outcome.state, outcome.plan_revision) == (PLANNED, 5)
    assert 'newer preference revision 3' in outcome.detail
    watch.saw_plan(3, 9)                      # a lower plan revision never replaces a higher
    assert watch.outcome(2).plan_revision == 5


def test_a_failed_status_for_the_revision_is_the_outcome_until_planning_moves_past_it():
    watch = PlanWatch()
    watch.saw_status('failed', 0, 'no key')   # the start-up failure is older than the request
    assert watch.outcome(1) is None
    watch.saw_status('failed', 1, 'cannot reach the server')
    assert (watch.outcome(1).state, watch.outcome(1).detail) == (FAILED, 'cannot reach the server')
    watch.saw_status('planning', 1, 'trying again')
    assert watch.outcome(1) is None


def test_wait_returns_when_the_plan_arrives_and_times_out_when_nothing_does():
    watch = PlanWatch()
    timer = threading.Timer(0.1, watch.saw_plan, (1, 1))
    timer.start()
    assert watch.wait(1, 30.0).state == PLANNED
    timed_out = watch.wait(2, 0.05)
    assert (timed_out.state, timed_out.plan_revision) == (TIMEOUT, 0)
    assert 'no plan for preference revision 2 within 0.05 s' == timed_out.detail
    watch.close()
    assert watch.wait(2, 30.0).detail == 'the gate is shutting down'


def test_request_ids_are_unique_and_count_in_order_across_threads():
    ids = RequestIds(boot='abc')
    assert [ids.next(), ids.next()] == ['abc-1', 'abc-2']
    seen = []
    workers = [threading.Thread(target=lambda: seen.extend(ids.next() for _ in range(200)))
               for _ in range(4)]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join()
    assert len(set(seen)) == 800
    assert RequestIds().boot != RequestIds().boot
