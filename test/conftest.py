"""Test-wide setup: every test process gets its own ROS domain, on localhost only.

Tests of modules that need ROS 2 are marked `ros` (ros_needs.py), so the ROS-free leg of CI
(Python 3.10, no ROS wheels) runs `-m "not ros"`. Tests that start ROS node processes and wait
on their discovery (test_graph_*.py, test_messages.py) are marked `graph`: the Kilted leg runs
`-m graph`, and scripts/test_legs.sh never runs two legs' graph tests at once.
"""

import fnmatch
import importlib.util
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import pytest  # noqa: E402
import ros_needs  # noqa: E402
import rosenv  # noqa: E402

HAVE_ROS = importlib.util.find_spec('rclpy') is not None

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
os.environ.pop('ROS_LOCALHOST_ONLY', None)
if 'AMENT_PREFIX_PATH' not in os.environ:
    os.environ['AMENT_PREFIX_PATH'] = rosenv.venv_prefix()
os.environ.setdefault('HF_HUB_OFFLINE', '1')
os.environ.setdefault('MPLBACKEND', 'Agg')

if HAVE_ROS:  # the ROS-free leg has neither rclpy nor domain_coordinator, nor needs a domain
    _DOMAIN = rosenv.isolated_domain()
    os.environ['ROS_DOMAIN_ID'] = str(_DOMAIN.__enter__())


_LEFT_OUT = []
# Modules whose tests start node processes and wait on discovery: marked `graph` here, and the
# only modules a `-m graph` run imports (collecting all of them took a minute under load).
GRAPH_MODULES = ('test_graph_*.py', 'test_messages.py')


def is_graph_module(path: str) -> bool:
    """Return True when the test module at `path` is one of GRAPH_MODULES."""
    return any(fnmatch.fnmatch(os.path.basename(path), pattern) for pattern in GRAPH_MODULES)


def pytest_ignore_collect(collection_path, config):
    """Under `-m "not ros"` (the ROS-free leg), do not import the modules that need ROS.

    Under `-m graph`, import only GRAPH_MODULES.
    """
    path = str(collection_path)
    if not (path.endswith('.py') and os.path.basename(path).startswith('test_')):
        return None
    markexpr = config.getoption('markexpr')
    if markexpr == 'not ros' and ros_needs.needs_ros(path):
        _LEFT_OUT.append(os.path.basename(path))
        return True
    if markexpr == 'graph' and not is_graph_module(path):
        return True
    return None


def pytest_collection_modifyitems(items):
    """Mark `ros` the tests whose module needs ROS 2 (ros_needs), `graph` GRAPH_MODULES' tests."""
    for item in items:
        if ros_needs.needs_ros(str(item.path)):
            item.add_marker(pytest.mark.ros)
        if is_graph_module(str(item.path)):
            item.add_marker(pytest.mark.graph)


def pytest_terminal_summary(terminalreporter):
    """Say which test modules the ROS-free leg left to the ROS legs."""
    if _LEFT_OUT:
        terminalreporter.write_line(f'not ros: {len(_LEFT_OUT)} test modules need ROS 2 and '
                                    f'run in the ROS legs: {", ".join(sorted(_LEFT_OUT))}')


@pytest.fixture(autouse=True)
def state_dir(tmp_path, monkeypatch):
    """Give every test its own durable-state directory (never the user's data dir).

    Child processes inherit it through the environment (`rosenv.child_env`).
    """
    path = tmp_path / 'state'
    monkeypatch.setenv('PLANNER_STATE_DIR', str(path))
    return path


@pytest.fixture
def context():
    """Give an in-process node test its own rclpy context (this process's ROS domain)."""
    import rclpy

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.try_shutdown(context=ctx)


@pytest.fixture
def viser_server():
    """Give a console test a real viser server on a free local port (stopped afterwards)."""
    import socket

    viser = pytest.importorskip('viser')
    with socket.socket() as sock:
        sock.bind(('127.0.0.1', 0))
        port = sock.getsockname()[1]
    srv = viser.ViserServer(host='127.0.0.1', port=port, verbose=False)
    yield srv
    srv.stop()
