"""The processes a one-command graph (`bringup`, `planner-demo`) starts beside its nodes.

Besides the executor (`bringup.start_executor`), two companions, each a `child.NodeProcess`
(its own process, given the caller's ROS arguments, so its namespace; SIGINT when the parent
dies):
- the web console (`console:=true|false`, `console_port:=N`, default 8080), at a lower CPU
  priority (`nice`): a viewer must not slow the graph on a busy machine, and viser's threads
  stay out of the graph's processes;
- the recorder (`record:=true|false`): its compression and writing use another core instead
  of the graph's GIL, and a recorder that fails cannot take the graph down; SIGINT closes the
  bag.

The switches are `name:=value` words outside `--ros-args`; they are taken off the command line
before rcl sees it, since rcl would read them as old-style remap rules.
"""

from __future__ import annotations

from dataclasses import dataclass
import signal
import sys
from typing import IO, List, Optional, Sequence, Tuple

from planner_pkg.nodes.child import NodeProcess, ros_args_only

__all__ = ['CONSOLE_NICE', 'Companions', 'DEFAULT_PORT', 'finish_recording', 'start_console',
           'start_recorder', 'stop_console', 'take_companions', 'take_switch']

DEFAULT_PORT = 8080
CONSOLE_NICE = 10
TRUE, FALSE = ('true', '1', 'yes', 'on'), ('false', '0', 'no', 'off')


@dataclass(frozen=True)
class Companions:
    """What the command line asked for: the console (and its port), the recorder."""

    console: bool = True
    port: int = DEFAULT_PORT
    record: bool = False


def _take(argv: Sequence[str], name: str) -> Tuple[Optional[str], List[str]]:
    """Return (the value of the last `name:=value` outside `--ros-args`, the other words)."""
    value, rest, ros = None, [], False
    for token in argv:
        ros = (ros or token == '--ros-args') and token != '--'
        key, sep, text = token.partition(':=')
        if ros or not sep or key != name:
            rest.append(token)
        else:
            value = text
    return value, rest


def take_switch(argv: Sequence[str], name: str, default: bool) -> Tuple[bool, List[str]]:
    """Return (value of `name:=true|false` in `argv`, `argv` without it); ValueError if bad."""
    text, rest = _take(argv, name)
    if text is None:
        return default, rest
    if text.strip().lower() not in TRUE + FALSE:
        raise ValueError(f'{name}:= takes true or false, not {text!r}')
    return text.strip().lower() in TRUE, rest


def take_companions(argv: Sequence[str], record: bool) -> Tuple[Companions, List[str]]:
    """Read `console:=`, `console_port:=` and `record:=` (default `record`) off `argv`."""
    console, rest = take_switch(argv, 'console', True)
    record, rest = take_switch(rest, 'record', record)
    port, rest = _take(rest, 'console_port')
    if port is not None and not (port.isdigit() and 0 < int(port) < 65536):
        raise ValueError(f'console_port:={port}: a port number 1..65535')
    return Companions(console, int(port) if port else DEFAULT_PORT, record), rest


def start_console(argv: Sequence[str], port: int, log: Optional[IO] = None) -> NodeProcess:
    """Start `console` on `port` with the ROS arguments of `argv`, at a lower CPU priority."""
    ros_args = ros_args_only(argv) + ['--ros-args', '-p', f'port:={port}']
    return NodeProcess('planner_pkg.nodes.console', ros_args, nice=CONSOLE_NICE,
                       output=log).start()


def stop_console(proc: Optional[NodeProcess]) -> None:
    """Stop the console (SIGINT, as Ctrl-C; killed after 10 s)."""
    if proc is not None:
        proc.stop(timeout=10.0)


def start_recorder(output: str, argv: Sequence[str], log_level: str = '') -> NodeProcess:
    """Start a recorder writing `output` with the ROS arguments of `argv`."""
    ros_args = ros_args_only(argv) + ['--ros-args', '-p', f'output:={output}']
    if log_level:
        ros_args += ['--log-level', log_level]
    return NodeProcess('planner_pkg.nodes.recorder', ros_args).start()


def finish_recording(proc: NodeProcess, folder: str, program: str) -> Optional[int]:
    """Stop the recorder (it closes the bag) and say where the bag is, or what went wrong."""
    code = proc.stop(timeout=30.0)
    if code == 0:
        print(f'bag: {folder}')
    elif code == -signal.SIGKILL:
        print(f'{program}: the recorder did not stop within 30 s and was killed; {folder} is '
              'readable up to its last flushed chunk (`recorder --recover FOLDER` completes '
              'it)', file=sys.stderr)
    else:
        print(f'{program}: the recorder exited with status {code} (its log is above); '
              f'{folder} may be missing or incomplete', file=sys.stderr)
    return code
