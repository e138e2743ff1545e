"""`record:=true|false` on bringup and planner-demo: taken before rcl could read it as a remap."""

from __future__ import annotations

import pytest

from planner_pkg.nodes.recording import ros_arguments, take_switch
from planner_pkg.tools.demo import parse_args


def test_take_switch_reads_and_removes_the_switch():
    assert take_switch(['--out', 'x', 'record:=false'], 'record', True) == (False,
                                                                             ['--out', 'x'])
    assert take_switch(['record:=True'], 'record', False) == (True, [])
    assert take_switch(['--ros-args', '-r', '__ns:=/r1'], 'record', True) == (
        True, ['--ros-args', '-r', '__ns:=/r1'])
    with pytest.raises(ValueError, match="record:= takes true or false, not 'maybe'"):
        take_switch(['record:=maybe'], 'record', True)


def test_ros_arguments_keeps_only_the_ros_parts():
    argv = ['--out', 'x', '--ros-args', '-r', '__ns:=/robot1', '--', '--gui']
    assert ros_arguments(argv) == ['--ros-args', '-r', '__ns:=/robot1', '--']
    assert ros_arguments(['--gui']) == []


def test_the_demo_takes_record_before_its_options_and_rcl():
    options = parse_args(['record:=false', '--no-snapshots', '--ros-args', '-r',
                          '__ns:=/robot1'])
    assert options.record is False and options.no_snapshots
    assert options.ros_argv == ['--no-snapshots', '--ros-args', '-r', '__ns:=/robot1']
    assert parse_args([]).record is True


def test_the_demo_refuses_a_bad_record_value(capsys):
    with pytest.raises(SystemExit) as stop:
        parse_args(['record:=sometimes'])
    assert stop.value.code == 2
    assert "record:= takes true or false, not 'sometimes'" in capsys.readouterr().err
