"""`record:=true|false` for bringup and planner-demo: the recorder as a process of its own.

The recorder runs in its own process (`python -m planner_pkg.nodes.recorder`), not as a node
of the graph's executor: its compression and writing then use the other core instead of
taking the graph's GIL, and a recorder that fails cannot take the graph down. It is given the
caller's ROS arguments (so `-r __ns:=/robot1` records that robot's namespace) and its
`output` folder; stopping it with SIGINT closes the bag.
"""

from __future__ import annotations

import signal
import subprocess
import sys
from typing import List, Optional, Sequence, Tuple

__all__ = ['finish_recording', 'ros_arguments', 'start_recorder', 'stop_recorder',
           'take_switch']

TRUE, FALSE = ('true', '1', 'yes', 'on'), ('false', '0', 'no', 'off')


def take_switch(argv: Sequence[str], name: str, default: bool) -> Tuple[bool, List[str]]:
    """Return (value of `name:=true|false` in `argv`, `argv` without it); ValueError if bad."""
    value, rest = default, []
    prefix = f'{name}:='
    for arg in argv:
        if not arg.startswith(prefix):
            rest.append(arg)
            continue
        text = arg[len(prefix):].strip().lower()
        if text not in TRUE + FALSE:
            raise ValueError(f'{name}:= takes true or false, not {arg[len(prefix):]!r}')
        value = text in TRUE
    return value, rest


def ros_arguments(argv: Sequence[str]) -> List[str]:
    """Return the `--ros-args ... [--]` parts of `argv` (empty when there are none)."""
    out: List[str] = []
    inside = False
    for arg in argv:
        if arg == '--ros-args':
            inside = True
            out.append(arg)
        elif inside and arg == '--':
            inside = False
            out.append(arg)
        elif inside:
            out.append(arg)
    return out


def start_recorder(output: str, argv: Optional[Sequence[str]] = None,
                   log_level: str = '') -> subprocess.Popen:
    """Start a recorder process writing `output` with the ROS arguments of `argv`."""
    cmd = [sys.executable, '-m', 'planner_pkg.nodes.recorder']
    cmd += ros_arguments(sys.argv if argv is None else argv)
    cmd += ['--ros-args', '-p', f'output:={output}']
    if log_level:
        cmd += ['--log-level', log_level]
    return subprocess.Popen(cmd)


def stop_recorder(proc: subprocess.Popen, timeout: float = 30.0) -> int:
    """Stop the recorder with SIGINT (it closes the bag); kill it after `timeout` s."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        print(f'recorder: did not stop within {timeout:g} s, killed (its bag is readable up to '
              'the last flushed chunk; `recorder --recover FOLDER` completes it)',
              file=sys.stderr)
        return proc.wait()


def finish_recording(proc: subprocess.Popen, folder: str, program: str) -> int:
    """Stop the recorder and say where the bag is, or that the recorder failed."""
    code = stop_recorder(proc)
    if code == 0:
        print(f'bag: {folder}')
    else:
        print(f'{program}: the recorder exited with status {code} (its log is above); '
              f'{folder} may be missing or incomplete', file=sys.stderr)
    return code
