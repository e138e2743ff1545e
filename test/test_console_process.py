"""How bringup and planner-demo read `console:=` and `console_port:=` and pass ROS args on."""

import pytest

from planner_pkg.nodes.console_process import DEFAULT_PORT, console_options, ros_arguments


def test_console_is_on_by_default_and_its_tokens_are_taken_out():
    assert console_options(['--interactive']) == (True, DEFAULT_PORT, ['--interactive'])
    wanted, port, rest = console_options(['console:=false', '--out', 'x', 'console_port:=9001'])
    assert (wanted, port, rest) == (False, 9001, ['--out', 'x'])
    assert console_options(['console:=True'])[0] is True


def test_inside_ros_args_the_same_text_is_left_to_ros():
    argv = ['--ros-args', '-p', 'console:=false', '--', 'console:=false']
    wanted, _, rest = console_options(argv)
    assert not wanted and rest == ['--ros-args', '-p', 'console:=false', '--']


@pytest.mark.parametrize('bad', ['console:=maybe', 'console_port:=0', 'console_port:=http'])
def test_bad_values_are_refused_with_the_reason(bad):
    with pytest.raises(ValueError, match=bad.split(':=')[0]):
        console_options([bad])


def test_the_console_gets_the_callers_ros_arguments():
    argv = ['--out', 'x', '--ros-args', '-r', '__ns:=/robot1', '--', '--verbose']
    assert ros_arguments(argv) == ['-r', '__ns:=/robot1']
