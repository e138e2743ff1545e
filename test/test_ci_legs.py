"""The CI legs (scripts/test_legs.sh): what each leg selects, and how its JUnit files count."""

import os
import subprocess
import sys

import conftest
import ros_needs

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
COUNTS = os.path.join(REPO, 'scripts', 'junit_counts.py')
LEGS = os.path.join(REPO, 'scripts', 'test_legs.sh')


def _junit(path, tests, failures=0, errors=0, skipped=0):
    path.write_text(f'<testsuites><testsuite name="pytest" tests="{tests}" failures="{failures}" '
                    f'errors="{errors}" skipped="{skipped}"/></testsuites>')
    return str(path)


def _counts(*args):
    return subprocess.run([sys.executable, COUNTS, *args], capture_output=True, text=True)


def _leg_runs(leg):
    """Return the marker expressions of a leg's pytest runs, read from test_legs.sh itself."""
    script = f'eval "$(sed -n \'/^leg_runs()/,/^}}/p\' {LEGS})"; leg_runs {leg}'
    out = subprocess.run(['bash', '-c', script], capture_output=True, text=True, check=True)
    return out.stdout.splitlines()


def test_a_legs_runs_add_up_and_failures_count_errors(tmp_path):
    first = _junit(tmp_path / 'a.xml', tests=10, failures=1, skipped=2)
    second = _junit(tmp_path / 'b.xml', tests=5, errors=1)
    assert _counts(first, second).stdout.strip() == '11 passed, 2 failed, 2 skipped'
    total = _counts('--total', first, str(tmp_path / 'missing.xml'))
    assert total.stdout.strip() == 'total: 7 passed, 1 failed, 2 skipped'


def test_a_run_that_ran_no_test_is_told_apart(tmp_path):
    assert _counts('--ran', _junit(tmp_path / 'ran.xml', tests=3, skipped=2)).returncode == 0
    assert _counts('--ran', _junit(tmp_path / 'none.xml', tests=0)).returncode == 1
    assert _counts('--ran', _junit(tmp_path / 'skips.xml', tests=2, skipped=2)).returncode == 1


def test_jazzy_runs_every_test_and_the_other_legs_their_markers():
    runs = _leg_runs('jazzy')
    assert runs == ['not graph', 'graph']  # complementary: every test runs in the jazzy leg
    assert _leg_runs('kilted') == ['graph']
    assert _leg_runs('py310') == ['not ros']


def test_graph_modules_exist_and_all_need_ros():
    names = sorted(os.listdir(os.path.dirname(os.path.abspath(__file__))))
    graph = [n for n in names if n.startswith('test_') and conftest.is_graph_module(n)]
    assert 'test_messages.py' in graph and len(graph) > 5, graph
    # A graph module that did not need ROS would run in the py310 leg, which has no ROS.
    path = os.path.dirname(os.path.abspath(__file__))
    assert [n for n in graph if not ros_needs.needs_ros(os.path.join(path, n))] == []
