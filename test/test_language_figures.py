"""The language-figures tool reports which items changed between two runs."""

from planner_pkg.tools.language_figures import _lines


def test_lines_name_the_items_that_changed():
    before = {'gate': {'k': {'accuracy': 0.5, 'items': {'a || b': True, 'c || d': False}}}}
    after = {'gate': {'k': {'accuracy': 1.0, 'items': {'a || b': True, 'c || d': True}}}}
    lines = _lines(after, before)
    assert lines[0].startswith('gate     k          1.000   (was 0.500; 1 items changed)')
    assert lines[1] == '    c || d: False -> True'
    assert _lines(after, None) == ['gate     k          1.000']
