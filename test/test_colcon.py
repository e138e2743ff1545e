"""colcon (from PyPI, in the venv) builds the packages of this repository in a workspace.

planner_pkg, planner_msgs (msg_defs/) and the TFMessage-only tf2_msgs (tf2_defs/, for
environments without a tf2_msgs of their own).
"""

import os
import shutil
import subprocess
import sys

import pytest
from rosenv import REPO, child_env

pytestmark = pytest.mark.ros  # colcon builds planner_msgs with the ROS 2 CMake packages


def test_colcon_build_yields_ros2_run_layout(tmp_path):
    colcon = os.path.join(os.path.dirname(sys.executable), 'colcon')
    if not os.path.exists(colcon):
        colcon = shutil.which('colcon')
    if colcon is None:
        pytest.fail('colcon is not installed in the venv (scripts/setup.sh installs it)')
    env = child_env(0, CMAKE_PREFIX_PATH=sys.prefix)
    out = subprocess.run(
        [colcon, '--log-base', str(tmp_path / 'log'), 'build',
         '--build-base', str(tmp_path / 'build'), '--install-base', str(tmp_path / 'install'),
         '--paths', REPO, os.path.join(REPO, 'msg_defs'), os.path.join(REPO, 'tf2_defs'),
         '--cmake-args', '-DBUILD_TESTING=OFF', f'-DPython3_EXECUTABLE={sys.executable}'],
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    install = tmp_path / 'install'
    executor = install / 'planner_pkg' / 'lib' / 'planner_pkg' / 'executor'
    assert executor.is_file() and os.access(executor, os.X_OK)
    assert (install / 'planner_pkg' / 'share' / 'planner_pkg' / 'launch').is_dir()
    assert (install / 'planner_msgs' / 'share' / 'planner_msgs' / 'msg' / 'Plan.msg').is_file()
    assert (install / 'planner_msgs' / 'share' / 'planner_msgs' / 'srv'
            / 'SubmitRequest.srv').is_file()
    assert (install / 'tf2_msgs' / 'share' / 'tf2_msgs' / 'msg' / 'TFMessage.msg').is_file()
    assert (install / 'planner_pkg' / 'share' / 'ament_index' / 'resource_index' / 'packages'
            / 'planner_pkg').is_file()
