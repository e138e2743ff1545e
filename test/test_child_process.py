"""The executor's child process of bringup/planner-demo (planner_pkg.nodes.child), no ROS."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from planner_pkg.nodes.child import NodeProcess, main, ros_args_only

# A stand-in for a node: writes its pid and arguments, then waits for a signal.
SLEEPER = textwrap.dedent("""
    import os, signal, sys
    with open(os.environ['SLEEPER_OUT'] + '.tmp', 'w') as out:
        out.write(f"{os.getpid()} {os.getppid()} {' '.join(sys.argv[1:])}")
    os.replace(os.environ['SLEEPER_OUT'] + '.tmp', os.environ['SLEEPER_OUT'])
    try:
        signal.pause()
    except KeyboardInterrupt:
        sys.exit(0)
""")


def test_ros_args_only_keeps_every_ros_block_and_drops_the_rest():
    argv = ['--single-process', '--ros-args', '--params-file', 'a.yaml', '--', '--verbose',
            '--ros-args', '-r', '__ns:=/robot1', '-p', 'x:=1']
    assert ros_args_only(argv) == ['--ros-args', '--params-file', 'a.yaml', '--',
                                   '--ros-args', '-r', '__ns:=/robot1', '-p', 'x:=1', '--']
    assert ros_args_only(['--no-snapshots', 'extra']) == []


def test_child_without_parent_and_module_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as stop:
        main(['not-a-pid'])
    assert stop.value.code == 2
    assert 'usage' in capsys.readouterr().err


def _wait_for(predicate, timeout: float, what: str) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError(f'timed out after {timeout:g} s waiting for {what}')
        time.sleep(0.05)  # polling another process's state: nothing to wait on


def _gone(pid: int) -> bool:
    """Return True when `pid` has exited (no such process, or a zombie nobody reaped yet)."""
    try:
        with open(f'/proc/{pid}/stat', encoding='utf-8') as stat:
            return stat.read().rpartition(')')[2].split()[0] == 'Z'
    except FileNotFoundError:
        return True


@pytest.fixture
def sleeper(tmp_path, monkeypatch):
    (tmp_path / 'sleeper_node.py').write_text(SLEEPER, encoding='utf-8')
    out = tmp_path / 'sleeper.out'
    monkeypatch.setenv('PYTHONPATH', os.pathsep.join([str(tmp_path)] + [
        p for p in os.environ.get('PYTHONPATH', '').split(os.pathsep) if p]))
    monkeypatch.setenv('SLEEPER_OUT', str(out))
    return out


def test_node_process_runs_the_module_with_its_ros_args_and_stops_on_sigint(sleeper):
    child = NodeProcess('sleeper_node', ['--ros-args', '-p', 'x:=1', '--']).start()
    try:
        _wait_for(sleeper.exists, 60, 'the child to start')
        pid, parent, *args = sleeper.read_text(encoding='utf-8').split()
        assert (int(pid), int(parent)) == (child.pid, os.getpid())
        assert args == ['--ros-args', '-p', 'x:=1', '--']
        assert child.alive and child.returncode is None
        assert os.getsid(child.pid) != os.getsid(0)   # a Ctrl-C in the terminal is ours
    finally:
        code = child.stop(timeout=30)
    assert code == 0 and not child.alive


def test_the_child_stops_on_sigint_even_when_started_with_sigint_ignored(sleeper):
    # A background job of a script (no job control) starts with SIGINT ignored; its children
    # inherit that. The child must still stop on the SIGINT that stop() sends.
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        child = NodeProcess('sleeper_node', []).start()
    finally:
        signal.signal(signal.SIGINT, previous)
    try:
        _wait_for(sleeper.exists, 60, 'the child to start')
    finally:
        code = child.stop(timeout=30)
    assert code == 0


@pytest.mark.skipif(not sys.platform.startswith('linux'), reason='checks /proc')
def test_the_child_is_interrupted_when_its_parent_dies(sleeper, tmp_path):
    parent = subprocess.Popen([sys.executable, '-c', textwrap.dedent(f"""
        import os, time
        from planner_pkg.nodes.child import NodeProcess
        NodeProcess('sleeper_node', []).start()
        while not os.path.exists({str(sleeper)!r}):
            time.sleep(0.05)
        os._exit(0)   # no clean-up: as if killed
    """)])
    assert parent.wait(timeout=60) == 0
    pid = int(sleeper.read_text(encoding='utf-8').split()[0])
    _wait_for(lambda: _gone(pid), 30, 'the orphaned child to exit')
