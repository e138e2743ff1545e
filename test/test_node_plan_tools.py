"""The demo's scripted rephrasing keeps every clause whole (pure helpers, no rclpy)."""

from planner_pkg.runtime.plan_diff import reworded


def test_reworded_reverses_clauses_and_keeps_groups_together():
    text = ('Put toys in the storage box, balls and books on the shelf, fruits in the fruit '
            'bowl, and recyclables in the recycling bin.')
    assert reworded(text) == ('Could you put recyclables in the recycling bin, fruits in the '
                              'fruit bowl, balls and books on the shelf, and toys in the '
                              'storage box?')


def test_reworded_splits_two_clauses_joined_by_and():
    assert reworded('Put clothes in the basket and toys in the drawer.') == (
        'Could you put toys in the drawer, and clothes in the basket?')


def test_reworded_single_clause_becomes_a_question():
    assert reworded('Put the shoes and socks on the rack.') == (
        'Could you put the shoes and socks on the rack?')


def test_format_diff_names_dropped_objects_on_one_line():
    from planner_pkg.runtime.plan_diff import diff_plans, format_diff

    old = [('toy car', 'box'), ('book', 'shelf'), ('magazine', 'shelf'), ('pear', 'bowl')]
    new = [('magazine', 'bin'), ('kiwi', 'bowl')]
    assert format_diff(diff_plans(old, new)) == [
        '  ~ magazine: shelf -> bin',
        '  + kiwi -> bowl',
        '  = no longer in the plan (done, or staying where they are): toy car, book, pear']
    assert format_diff(diff_plans(old, old)) == ['  (no destination changed)']
