"""Test-wide setup: every test process gets its own ROS domain, on localhost only."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import pytest  # noqa: E402
import rosenv  # noqa: E402

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
os.environ.pop('ROS_LOCALHOST_ONLY', None)
if 'AMENT_PREFIX_PATH' not in os.environ:
    os.environ['AMENT_PREFIX_PATH'] = rosenv.venv_prefix()
os.environ.setdefault('HF_HUB_OFFLINE', '1')
os.environ.setdefault('MPLBACKEND', 'Agg')

_DOMAIN = rosenv.isolated_domain()
os.environ['ROS_DOMAIN_ID'] = str(_DOMAIN.__enter__())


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
