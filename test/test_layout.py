"""The installed layout: ament index, share/ files, and ros2-run launchers for every script."""

import os
import subprocess
import sys

from ament_index_python.packages import get_package_prefix, get_package_share_directory
import pytest
from rosenv import REPO, child_env

NODES = ['summarizer', 'semantic_gate', 'replanner', 'executor', 'sim_arm', 'say', 'bringup',
         'console', 'recorder', 'foxglove_bridge']
TOOLS = ['planner-demo', 'planner-eval']


def test_ament_index_finds_both_packages():
    prefix = get_package_prefix('planner_pkg')
    assert os.path.realpath(prefix) == os.path.realpath(sys.prefix)
    assert os.path.isfile(os.path.join(get_package_share_directory('planner_msgs'),
                                       'msg', 'Plan.msg'))


def test_share_holds_package_xml_config_and_launch():
    share = get_package_share_directory('planner_pkg')
    assert os.path.isfile(os.path.join(share, 'package.xml'))
    for folder in ('config', 'launch'):
        source = {os.path.relpath(os.path.join(d, f), os.path.join(REPO, folder))
                  for d, _, fs in os.walk(os.path.join(REPO, folder)) for f in fs}
        installed = {os.path.relpath(os.path.join(d, f), os.path.join(share, folder))
                     for d, _, fs in os.walk(os.path.join(share, folder)) for f in fs}
        assert source, f'{folder}/ is empty in the repository'
        assert source <= installed, f'not installed from {folder}/: {sorted(source - installed)}'


def test_ament_prefix_path_needs_no_export(tmp_path):
    env = child_env(0, source_tree=False)
    env.pop('AMENT_PREFIX_PATH')
    out = subprocess.run(
        [sys.executable, '-c',
         'from ament_index_python.packages import get_package_prefix as g;'
         'print(g("planner_pkg"))'],
        env=env, cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert os.path.realpath(out.stdout.strip()) == os.path.realpath(sys.prefix)


@pytest.mark.parametrize('name', NODES + TOOLS)
def test_every_script_runs_from_lib_and_bin(name, tmp_path):
    """The installed scripts run from outside the source tree (only what is installed)."""
    prefix = get_package_prefix('planner_pkg')
    for path in (os.path.join(prefix, 'lib', 'planner_pkg', name),
                 os.path.join(prefix, 'bin', name)):
        assert os.access(path, os.X_OK), f'{path} is missing or not executable'
    out = subprocess.run([os.path.join(prefix, 'lib', 'planner_pkg', name), '--help'],
                         env=child_env(0, source_tree=False), cwd=tmp_path,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert 'usage' in (out.stdout + out.stderr).lower()


def test_every_source_and_data_file_is_installed():
    """Each module and data file of the two Python packages is in the installed copy."""
    import sysconfig

    missing = []
    for package in ('planner_pkg', 'sim_bridge'):
        installed = [os.path.join(sysconfig.get_paths()['purelib'], package)]
        assert os.path.isdir(installed[0]), f'{package} is not installed in the venv'
        for folder, dirs, files in os.walk(os.path.join(REPO, package)):
            dirs[:] = [d for d in dirs if d != '__pycache__']
            for name in files:
                rel = os.path.relpath(os.path.join(folder, name), os.path.join(REPO, package))
                if not name.endswith(('.pyc', '~')) and not os.path.exists(
                        os.path.join(installed[0], rel)):
                    missing.append(f'{package}/{rel}')
    assert not missing, f'not installed (package_data or __init__.py missing): {missing}'
