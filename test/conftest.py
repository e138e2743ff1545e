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


@pytest.fixture
def context():
    """Give an in-process node test its own rclpy context (this process's ROS domain)."""
    import rclpy

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.try_shutdown(context=ctx)
