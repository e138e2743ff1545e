"""Build planner_pkg: an ament_python package that also installs the `sim_bridge` package.

Two layouts are supported from this one file:
- colcon (`colcon build --paths . msg_defs`): setup.cfg puts the console scripts in
  `<prefix>/lib/planner_pkg/`, where `ros2 run` looks.
- pip into a venv (`pip install .`): console scripts go to `<venv>/bin`; the wheel also carries a
  small launcher per node in `<venv>/lib/planner_pkg/` so `ros2 run` finds them there too.
"""

from glob import glob
import os
import sys

from setuptools import find_packages, setup

PACKAGE = 'planner_pkg'
HERE = os.path.dirname(os.path.abspath(__file__))

NODES = ['summarizer', 'semantic_gate', 'replanner', 'executor', 'sim_arm', 'say', 'bringup',
         'console', 'recorder', 'foxglove_bridge']
CONSOLE_SCRIPTS = [f'{name} = planner_pkg.nodes.{name}:main' for name in NODES] + [
    'planner-demo = planner_pkg.tools.demo:main',
    'planner-eval = planner_pkg.evaluation.cli:main',
    'planner-gate-calibrate = planner_pkg.tools.calibrate_gate:main',
    'sim-bench = planner_pkg.tools.bench_sim:main',
]
ROS_RUN_SCRIPTS = NODES + ['planner-demo', 'planner-eval']


def tree(target: str, source: str):
    """Return data_files entries that mirror `source` (relative to HERE) under `target`."""
    entries = []
    for folder, _, files in os.walk(os.path.join(HERE, source)):
        files = [f for f in files if not f.endswith(('.pyc', '~'))]
        if files:
            rel = os.path.relpath(folder, HERE)
            sub = os.path.relpath(folder, os.path.join(HERE, source))
            dest = os.path.normpath(os.path.join(target, sub))
            entries.append((dest, [os.path.join(rel, f) for f in sorted(files)]))
    return entries


data_files = [
    ('share/ament_index/resource_index/packages', [f'resource/{PACKAGE}']),
    (f'share/{PACKAGE}', ['package.xml']),
    (f'share/{PACKAGE}/launch', sorted(glob('launch/*.py'))),
]
data_files += tree(f'share/{PACKAGE}/config', 'config')

# A wheel build (pip) has no setup.cfg install_scripts step that lands in lib/<pkg>, so ship
# launchers there as data; colcon's `setup.py install/develop` already writes real scripts there.
if {'bdist_wheel', 'editable_wheel'} & set(sys.argv):
    data_files.append((f'lib/{PACKAGE}', [f'scripts/ros_run/{n}' for n in ROS_RUN_SCRIPTS]))

setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'test.*']),
    package_data={
        'planner_pkg': ['data/*.yml', 'data/*.txt', 'data/tidybot/*', 'core/prompts/*.txt',
                        'core/offline/*.yml', 'core/offline/*.yaml', 'core/offline/*.txt',
                        'core/offline/*.json', 'core/language/*.yaml', 'gate/*.yml',
                        'gate/*.yaml', 'gate/*.txt'],
        'sim_bridge': ['*.yml', '*.yaml', 'assets/*'],
    },
    data_files=data_files,
    install_requires=['setuptools'],
    # The live Foxglove bridge (planner_pkg/nodes/foxglove_bridge.py): pip install '.[foxglove]'
    extras_require={'foxglove': ['foxglove-sdk>=0.30']},
    zip_safe=False,
    maintainer='planner_pkg maintainers',
    maintainer_email='maintainers@planner-pkg.dev',
    description='Closed-loop household tidying planner on ROS 2 (TidyBot-style preferences).',
    license='Apache-2.0',
    python_requires='>=3.10',
    entry_points={'console_scripts': CONSOLE_SCRIPTS},
)
