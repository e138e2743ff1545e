"""The executor as a child process of a one-command graph (`bringup`, `planner-demo`).

Why: CPython runs one thread at a time per process (the GIL). With all four nodes in one
process, the executor's arm thread waits for the GIL after every blocking call between two
steps (the journal's SQLite commit, a publish, a log line) whenever another node runs Python
code: the semantic gate loading and warming up its models, a gate decision, a plan. That made
the step-to-step gap p95 20-200 ms in one process; with the executor (the sequencer and the
world it owns) in its own process it is p95 7 ms (README, benchmark section). The other nodes
share one process, as before (one copy of the embedding model).

`NodeProcess` starts `python -m planner_pkg.nodes.child PARENT MODULE ARGS...`, which arranges
to get SIGINT (a clean Ctrl-C: the step in progress finishes) when the parent dies, then runs
MODULE as `__main__` with ARGS. The child has its own session, so a Ctrl-C in the terminal
reaches the parent only and the parent stops the child once (`stop`).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import runpy
import shutil
import signal
import subprocess
import sys
import threading
import time
from typing import IO, List, Optional, Sequence

import planner_pkg

PR_SET_PDEATHSIG = 1


def niced(cmd: List[str], nice: int) -> List[str]:
    """Return `cmd` run at CPU priority `nice` (as it is where `nice` is missing, or for 0)."""
    return ['nice', '-n', str(nice)] + cmd if nice and shutil.which('nice') else cmd


def ros_args_only(argv: Sequence[str]) -> List[str]:
    """Return the ROS arguments of `argv`: every `--ros-args ... [--]` block, in order."""
    out: List[str] = []
    inside = False
    for token in argv:
        if token == '--ros-args':
            inside = True
            out.append(token)
        elif inside and token == '--':
            inside = False
            out.append(token)
        elif inside:
            out.append(token)
    if inside:
        out.append('--')
    return out


class NodeProcess:
    """One node's console script (`module`'s main) run as a child process with `ros_args`.

    `nice` lowers its CPU priority (where `nice` exists); `output` takes its stdout and stderr
    (default: this process's).
    """

    def __init__(self, module: str, ros_args: Sequence[str], nice: int = 0,
                 output: Optional[IO] = None) -> None:
        self.module = module
        self.ros_args = list(ros_args)
        self.nice = nice
        self.output = output
        self.proc: Optional[subprocess.Popen] = None

    def start(self) -> 'NodeProcess':
        """Start the child (same interpreter, same planner_pkg as this process); return self."""
        root = os.path.dirname(os.path.dirname(os.path.abspath(planner_pkg.__file__)))
        env = dict(os.environ)
        if os.path.basename(root) not in ('site-packages', 'dist-packages'):
            # A source tree (a checkout, a worktree under test) comes first for the child too.
            paths = [p for p in env.get('PYTHONPATH', '').split(os.pathsep) if p]
            env['PYTHONPATH'] = os.pathsep.join([root] + paths)
        cmd = niced([sys.executable, '-m', 'planner_pkg.nodes.child', str(os.getpid()),
                     self.module], self.nice)
        self.proc = subprocess.Popen(cmd + self.ros_args, env=env, start_new_session=True,
                                     stdout=self.output, stderr=subprocess.STDOUT
                                     if self.output is not None else None)
        return self

    @property
    def pid(self) -> int:
        """Return the child's process id (0 before `start`)."""
        return self.proc.pid if self.proc is not None else 0

    @property
    def alive(self) -> bool:
        """Return True while the child runs."""
        return self.proc is not None and self.proc.poll() is None

    @property
    def returncode(self) -> Optional[int]:
        """Return the child's exit code, None while it runs (or before `start`)."""
        return None if self.proc is None else self.proc.poll()

    def interrupt(self) -> None:
        """Send the child SIGINT (Ctrl-C) once, without waiting."""
        if self.alive:
            self.proc.send_signal(signal.SIGINT)

    def stop(self, timeout: float = 60.0) -> Optional[int]:
        """Interrupt the child and wait up to `timeout` s (then kill it); return its code."""
        if self.proc is None:
            return None
        self.interrupt()
        try:
            return self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            print(f'{self.module}: did not stop within {timeout:g} s after SIGINT; killed',
                  file=sys.stderr)
            self.proc.kill()
            return self.proc.wait()


def _follow_parent(parent: int) -> None:
    """Get SIGINT when `parent` is gone: prctl on Linux, else a thread that polls."""
    libc_name = ctypes.util.find_library('c') if sys.platform.startswith('linux') else None
    if libc_name:
        libc = ctypes.CDLL(libc_name, use_errno=True)
        if libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGINT), 0, 0, 0) == 0:
            if os.getppid() != parent:   # the parent died before prctl took effect
                os.kill(os.getpid(), signal.SIGINT)
            return

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)   # polling the parent: nothing to wait on portably
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=watch, name='parent-watch', daemon=True).start()


def main(argv: Optional[Sequence[str]] = None) -> None:
    """Be the child: `PARENT_PID MODULE ARGS...` runs MODULE as a script with ARGS."""
    args = list(sys.argv[1:] if argv is None else argv)
    if len(args) < 2 or not args[0].isdigit():
        print('usage: python -m planner_pkg.nodes.child PARENT_PID MODULE [ARGS...]',
              file=sys.stderr)
        raise SystemExit(2)
    parent, module = int(args[0]), args[1]
    # A shell without job control starts background commands with SIGINT ignored, and a
    # child inherits that; Python then installs no handler, and stop() would wait in vain.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    _follow_parent(parent)
    sys.argv = [module] + args[2:]
    runpy.run_module(module, run_name='__main__', alter_sys=True)


if __name__ == '__main__':
    main()
