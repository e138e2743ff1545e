"""Start the web console beside `bringup` and `planner-demo`, as a process of its own.

The console's web server (viser: an asyncio loop and a thread pool) stays out of the graph's
process, so it cannot add to the step gaps of the nodes there. `console:=false` on the command
line turns it off, `console_port:=N` moves it (default 8080).
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
from typing import IO, List, Optional, Sequence, Tuple

DEFAULT_PORT = 8080
TRUE, FALSE = ('true', '1', 'yes', 'on'), ('false', '0', 'no', 'off')


def console_options(argv: Sequence[str]) -> Tuple[bool, int, List[str]]:
    """Return (start it, port, argv without the console's `name:=value` tokens).

    Raise ValueError for a value that is not a boolean or a port number.
    """
    wanted, port, rest = True, DEFAULT_PORT, []
    ros = False
    for token in argv:
        ros = ros or token == '--ros-args'
        ros = ros and token != '--'
        name, sep, value = token.partition(':=')
        if ros or not sep or name not in ('console', 'console_port'):
            rest.append(token)
        elif name == 'console':
            if value.lower() not in TRUE + FALSE:
                raise ValueError(f'console:={value}: say console:=true or console:=false')
            wanted = value.lower() in TRUE
        else:
            if not value.isdigit() or not 0 < int(value) < 65536:
                raise ValueError(f'console_port:={value}: a port number 1..65535')
            port = int(value)
    return wanted, port, rest


def ros_arguments(argv: Sequence[str]) -> List[str]:
    """Return the `--ros-args ... [--]` parts of `argv` (remaps, namespace, parameters)."""
    out: List[str] = []
    inside = False
    for token in argv:
        if token == '--ros-args':
            inside = True
        elif token == '--':
            inside = False
        elif inside:
            out.append(token)
    return out


# The console is a viewer: on a busy machine the graph's nodes go first (`nice`).
NICE = 10


def start_console(argv: Sequence[str], port: int, log: Optional[IO] = None,
                  extra: Sequence[str] = ()) -> subprocess.Popen:
    """Start `console` with the caller's ROS arguments (so its namespace), on `port`.

    It runs at a lower CPU priority (`nice -n NICE`, where `nice` exists).
    """
    nice = ['nice', '-n', str(NICE)] if shutil.which('nice') else []
    cmd = [*nice, sys.executable, '-m', 'planner_pkg.nodes.console', '--ros-args',
           *ros_arguments(argv), *extra, '-p', f'port:={port}']
    return subprocess.Popen(cmd, env=dict(os.environ), stdout=log, stderr=subprocess.STDOUT
                            if log is not None else None, start_new_session=True)


def stop_console(proc: Optional[subprocess.Popen], timeout: float = 10.0) -> None:
    """Stop the console with SIGINT (as Ctrl-C), then harder if it does not go."""
    if proc is None or proc.poll() is not None:
        return
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=timeout)
