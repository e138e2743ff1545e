"""Helpers for tests that run ROS 2 processes: isolated domains and child environments."""

from __future__ import annotations

import contextlib
import os
import sys
import time
from typing import Callable, Dict, Iterator

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def venv_prefix() -> str:
    """Return the prefix of the running interpreter (the project venv in tests)."""
    return sys.prefix


def child_env(domain_id: int, source_tree: bool = True, **extra: str) -> Dict[str, str]:
    """Return a full copy of the environment for a ROS child process on `domain_id`.

    The full environment matters: the ROS wheels re-execute Python with LD_LIBRARY_PATH.
    `source_tree` puts the repository first on PYTHONPATH (tests of the working tree); without
    it the child runs only what is installed (tests of the installed layout).
    """
    env = dict(os.environ)
    prefixes = [p for p in env.get('AMENT_PREFIX_PATH', '').split(os.pathsep) if p]
    if venv_prefix() not in prefixes:
        prefixes.insert(0, venv_prefix())
    env.update({
        'AMENT_PREFIX_PATH': os.pathsep.join(prefixes),
        'ROS_DOMAIN_ID': str(domain_id),
        'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST',
        'PYTHONUNBUFFERED': '1',
    })
    paths = [p for p in env.get('PYTHONPATH', '').split(os.pathsep)
             if p and os.path.realpath(p) != os.path.realpath(REPO)]
    env['PYTHONPATH'] = os.pathsep.join(([REPO] if source_tree else []) + paths)
    env.pop('ROS_LOCALHOST_ONLY', None)
    env.update(extra)
    return env


@contextlib.contextmanager
def isolated_domain() -> Iterator[int]:
    """Reserve a ROS_DOMAIN_ID no other test process on this machine is using."""
    import domain_coordinator

    with domain_coordinator.domain_id() as domain:
        yield domain


def spin_until(executor, predicate: Callable[[], bool], timeout: float) -> bool:
    """Spin `executor` in 50 ms steps until `predicate()` holds or `timeout` s pass.

    Return the predicate's last value (in-process node tests wait on state, not on sleeps).
    """
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and not predicate():
        executor.spin_once(timeout_sec=0.05)
    return bool(predicate())
