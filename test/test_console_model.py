"""The console's model and panels, without ROS: step states, verdicts, diffs, bad input."""

from planner_pkg.runtime.console_model import (
    DONE,
    FAILED,
    IN_PROGRESS,
    PENDING,
    RETRYING,
    SUPERSEDED,
    ConsoleModel,
    PlanInfo,
    PreferenceInfo,
    StatusInfo,
    StepOutcome,
    Verdict,
)
from planner_pkg.runtime.console_view import (
    SceneInfo,
    answer_markdown,
    plan_markdown,
    preference_markdown,
    scene_markdown,
    status_markdown,
    timeline_markdown,
)

FIRST = PlanInfo(1, 0, (('toy car', 'storage box'), ('banana', 'coffee table'),
                        ('lego brick', 'storage box')), 'embedding', 'few_shot')
SECOND = PlanInfo(2, 1, (('toy car', 'shelf'), ('lego brick', 'shelf')), 'embedding',
                  'few_shot')


def model_with_first_plan() -> ConsoleModel:
    model = ConsoleModel(clock=iter(range(1000)).__next__)
    model.see_status(StatusInfo('ready', 1))
    assert model.see_plan(FIRST)
    return model


def test_step_states_follow_outcomes_and_supersession():
    model = model_with_first_plan()
    assert model.step_states(FIRST) == [IN_PROGRESS, PENDING, PENDING]
    model.see_outcome(StepOutcome(1, 0, 'toy car', 'storage box', True))
    model.see_outcome(StepOutcome(1, 1, 'banana', 'coffee table', False, 'grasp_failed',
                                  final=False))
    assert model.step_states(FIRST) == [DONE, RETRYING, PENDING]
    model.see_outcome(StepOutcome(1, 1, 'banana', 'coffee table', False, 'grasp_failed'))
    assert model.step_states(FIRST) == [DONE, FAILED, IN_PROGRESS]
    assert model.see_plan(SECOND) and not model.see_plan(SECOND)
    assert model.step_states(FIRST) == [DONE, FAILED, SUPERSEDED]
    assert model.step_states(SECOND) == [IN_PROGRESS, PENDING]
    model.see_status(StatusInfo('idle', 2))
    assert model.step_states(SECOND) == [PENDING, PENDING]


def test_plan_panel_shows_states_superseded_steps_and_the_diff():
    model = model_with_first_plan()
    model.see_outcome(StepOutcome(1, 0, 'toy car', 'storage box', True))
    model.see_plan(SECOND)
    text = plan_markdown(model)
    assert '**Plan revision 2** (preference revision 1' in text
    assert '0. toy car → shelf: in progress' in text
    assert 'Superseded steps of revision 1: banana → coffee table, lego brick → storage box' \
        in text
    assert 'Changes of revision 2 against revision 1:' in text
    assert 'toy car: storage box -> shelf' in text
    assert 'no longer in the plan' in text and 'banana' in text


def test_a_submitted_new_request_shows_its_verdict_and_plan_diff():
    model = model_with_first_plan()
    request = model.submit('Actually, the toys go on the shelf.')
    assert 'Waiting for the gate' in answer_markdown(model)
    model.answered(request.ticket, Verdict('new', 'new_assignment', request.text, 'ab-3',
                                           0.41, '', 1, 2, 'planned'))
    assert '(plan revision 2 not received yet)' in answer_markdown(model)
    model.see_plan(SECOND)
    text = answer_markdown(model)
    assert '**Verdict: new** (new\\_assignment), request id ab-3' in text
    assert '**New plan revision 2** against revision 1:' in text
    assert 'lego brick: storage box -> shelf' in text
    # The same decision arrives on /gate_decision: not a second timeline row.
    rows = len(model.events)
    model.see_decision(Verdict('new', 'new_assignment', request.text, 'ab-3'))
    assert len(model.events) == rows


def test_two_identical_requests_keep_their_own_answers():
    model = model_with_first_plan()
    first = model.submit('put the toys on the shelf')
    second = model.submit('put the toys on the shelf')
    model.answered(second.ticket, Verdict('rephrase', 'same_text', second.text, 'ab-5'))
    model.answered(first.ticket, Verdict('new', 'new_assignment', first.text, 'ab-4', 0, '',
                                         1, 2, 'planned'))
    assert model.requests[0].verdict.request_id == 'ab-4'
    assert '**Verdict: rephrase**' in answer_markdown(model)
    assert 'No new plan revision (still revision 1)' in answer_markdown(model)
    # /gate_decision before the answer, or after it: one timeline row per decision.
    third = model.submit('again')
    rows = len(model.events)
    model.see_decision(Verdict('rejected', 'rate_limited', 'again', 'ab-7'))
    model.answered(third.ticket, Verdict('rejected', 'rate_limited', 'again', 'ab-7'))
    assert len(model.events) == rows + 1 and 'request #3' in model.events[-1].text


def test_rejections_and_huge_input_are_shown_not_lost():
    model = model_with_first_plan()
    huge = 'put the toys ' * 5000
    request = model.submit(huge)
    assert model.requests[-1].text == huge  # kept whole
    model.answered(request.ticket, Verdict('rejected', 'too_long', huge[:100], 'ab-6'))
    text = answer_markdown(model)
    assert f'… ({len(huge)} characters)' in text and len(text) < 1000
    assert '**Verdict: rejected** (too\\_long)' in text
    assert 'your text is still in the box' in text
    model.failed(model.submit('').ticket, 'the gate did not answer within 120 s')
    assert 'Not answered:' in answer_markdown(model)


def test_a_request_sent_on_the_topic_takes_the_matching_gate_decision():
    model = model_with_first_plan()
    request = model.submit('  ')
    model.rerouted(request.ticket, 'user_feedback')
    assert 'not available: sent on user\\_feedback' in answer_markdown(model).replace(
        'user_feedback', 'user\\_feedback')
    model.see_decision(Verdict('new', 'new_assignment', 'something else', 'cd-1'))
    assert model.requests[-1].verdict is None
    model.see_decision(Verdict('rejected', 'empty', '', 'cd-2'))
    assert model.requests[-1].verdict.reason == 'empty'


def test_markdown_in_user_text_is_escaped():
    model = model_with_first_plan()
    model.submit('<script>alert(1)</script> **bold** [link](http://x)')
    text = answer_markdown(model)
    assert '\\<script>' in text and text.count('<') == text.count('\\<')
    assert '**bold**' not in text and '\\[link\\]' in text


def test_preference_status_and_timeline_panels():
    model = ConsoleModel(clock=iter(range(1000)).__next__)
    assert 'waiting for /preference' in preference_markdown(model)
    assert 'waiting for /planner_status' in status_markdown(model)
    summary = PreferenceInfo(0, 'Toys in the box.', 'summary', ('Toys in the box.',))
    update = PreferenceInfo(1, 'merged', 'feedback', ('Toys in the box.', 'Toys on the shelf.'))
    assert model.see_preference(update) and not model.see_preference(summary)
    text = preference_markdown(model)
    assert '**Preference revision 1**' in text and 'Original summary: "Toys in the box."' \
        in text and '1. "Toys on the shelf."' in text
    assert model.summary == summary
    model.see_status(StatusInfo('failed', 1, 'backend down', ('apple: grasp_failed',)))
    assert '**Planner: failed**' in status_markdown(model)
    assert 'Needs help: apple: grasp\\_failed' in status_markdown(model)
    model.see_plan(FIRST)
    rows = timeline_markdown(model).splitlines()
    assert 'plan revision 1' in rows[0] and 'planner failed' in rows[1]


def test_scene_panel_names_the_robot_joints_markers_and_labels():
    empty = scene_markdown(SceneInfo())
    assert 'waiting for robot_description' in empty and 'joint_states: none yet' in empty
    assert 'Markers: none yet' in empty
    text = scene_markdown(SceneInfo('meshes', 40, 1.234, {'receptacles': 2, 'objects': 3,
                                                         'labels': 5, 'debug': 1},
                                    ('toy_car*', 'apple')))
    assert '**Robot**: drawn from robot_description (meshes)' in text
    assert 'joint_states: 40 received, the joints moved up to 1.23 from the first' in text
    assert 'Markers drawn: 2 receptacles, 3 objects, 0 plan arrows, 1 debug' in text
    assert 'Labels: apple, toy\\_car\\*' in text   # names are data: markdown escaped


def test_the_preference_panel_says_what_the_robot_understood():
    from planner_pkg.core.language.rules import in_force, preference_rules_of
    from planner_pkg.core.types import Preference

    history = ['Put toys in the box and books on the shelf.', 'Actually, books in the box.',
               'Everything else goes under the bed.', 'The cup goes where the books go.']
    preference = Preference(' '.join(history), revision=3, history=history)
    rules = in_force(preference_rules_of(preference, ['box', 'shelf', 'bed']))
    model = ConsoleModel(clock=iter(range(1000)).__next__)
    model.see_preference(PreferenceInfo(3, 'merged', 'feedback', tuple(history), tuple(rules)))
    text = preference_markdown(model)
    assert 'Understood (the rules in force):' in text
    assert '- toys -> box (from revision 0)' in text
    assert '- books -> box (from revision 1)' in text
    assert 'books -> shelf' not in text       # overridden by revision 1
    assert '- everything else -> under bed (from revision 2)' in text
    assert '- cup -> where the books go (from revision 3)' in text
