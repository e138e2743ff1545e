"""The companions of bringup and planner-demo: `console:=`, `console_port:=`, `record:=`.

They are read off the command line before rcl sees it (rcl would take `name:=value` for an
old-style remap rule), and the console and the recorder get the caller's ROS arguments.
"""

from __future__ import annotations

import pytest

from planner_pkg.nodes.child import ros_args_only
from planner_pkg.nodes.companions import DEFAULT_PORT, Companions, take_companions, take_switch
from planner_pkg.tools.demo_args import parse_args


def test_the_console_is_on_and_the_recorder_as_the_caller_says_by_default():
    assert take_companions(['--interactive'], record=False) == (
        Companions(True, DEFAULT_PORT, False), ['--interactive'])
    assert take_companions([], record=True)[0].record is True


def test_the_switches_are_read_and_taken_out():
    wanted, rest = take_companions(['console:=false', '--out', 'x', 'console_port:=9001',
                                    'record:=True'], record=False)
    assert wanted == Companions(False, 9001, True) and rest == ['--out', 'x']


def test_inside_ros_args_the_same_text_is_left_to_ros():
    argv = ['--ros-args', '-p', 'console:=false', '--', 'console:=false']
    wanted, rest = take_companions(argv, record=False)
    assert not wanted.console and rest == ['--ros-args', '-p', 'console:=false', '--']
    assert take_switch(['--ros-args', '-p', 'record:=false'], 'record', True) == (
        True, ['--ros-args', '-p', 'record:=false'])


@pytest.mark.parametrize('bad', ['console:=maybe', 'console_port:=0', 'console_port:=http',
                                 'record:=sometimes'])
def test_bad_values_are_refused_with_the_reason(bad):
    with pytest.raises(ValueError, match=bad.split(':=')[0]):
        take_companions([bad], record=True)


def test_the_children_get_the_callers_ros_arguments():
    argv = ['--out', 'x', '--ros-args', '-r', '__ns:=/robot1', '--', '--verbose']
    assert ros_args_only(argv) == ['--ros-args', '-r', '__ns:=/robot1', '--']
    assert ros_args_only(['--gui']) == []


def test_the_demo_takes_its_switches_before_its_options_and_rcl():
    options = parse_args(['record:=false', 'console:=false', '--no-snapshots', '--ros-args',
                          '-r', '__ns:=/robot1'])
    assert options.companions == Companions(False, DEFAULT_PORT, False)
    assert options.no_snapshots
    assert options.ros_argv == ['--no-snapshots', '--ros-args', '-r', '__ns:=/robot1']
    assert parse_args([]).companions == Companions(True, DEFAULT_PORT, True)


def test_the_demo_refuses_a_bad_record_value(capsys):
    with pytest.raises(SystemExit) as stop:
        parse_args(['record:=sometimes'])
    assert stop.value.code == 2
    assert "record:= takes true or false, not 'sometimes'" in capsys.readouterr().err
