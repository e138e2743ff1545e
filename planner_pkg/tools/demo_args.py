"""`planner-demo`'s command line and run folder: what to run, where, with which parameters."""

from __future__ import annotations

import argparse
from dataclasses import dataclass
import datetime
import os
from typing import Any, Dict, List

from rclpy.utilities import remove_ros_args

from planner_pkg.core.data import load_examples
from planner_pkg.core.resources import config_path
from planner_pkg.nodes.bringup import graph_args
from planner_pkg.nodes.companions import take_companions

__all__ = ['DemoRun', 'default_run_dir', 'parse_args', 'prepare', 'ros_overrides']


@dataclass(frozen=True)
class DemoRun:
    """One run: its folder (made), the script of its user, the graph's ROS arguments."""

    folder: str
    script: Dict[str, Any]
    ros_args: List[str]


def default_run_dir() -> str:
    """Return runs/demo-<timestamp> under the current directory."""
    stamp = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
    return os.path.join('runs', f'demo-{stamp}')


def parse_args(argv: List[str]) -> argparse.Namespace:
    """Parse the demo's command line (no program name).

    `record:=`, `console:=` and `console_port:=` are taken out first (`options.companions`):
    rcl would read them as old-style remap rules. `options.ros_argv` is the rest.
    """
    parser = argparse.ArgumentParser(
        prog='planner-demo', description='Run the offline closed-loop tidying demo: the arm '
        'tidies the default scene, a scripted user sends a rephrasing (ignored) and a '
        'conflicting request mid-task (replan). Exits 0 only if every object ends where the '
        'final preference wants it.', epilog='record:=true|false (default true): record '
        'every topic into <run folder>/bag, a rosbag2 (MCAP) folder. console:=true|false '
        '(default true): the web console, console_port:=N (default 8080).')
    parser.add_argument('--examples', default='living_room',
                        help='examples file (name under config/examples/ or a path) with the '
                        'example placements and the scripted user (default: living_room)')
    parser.add_argument('--out', default='',
                        help='run folder (default: runs/demo-<timestamp>)')
    parser.add_argument('--backend', default='embedding',
                        help='planner/summary backend (default: embedding, offline)')
    parser.add_argument('--interactive', action='store_true',
                        help='no scripted user: run the graph until Ctrl-C; send requests '
                        'with `say "..."` from another terminal')
    parser.add_argument('--gui', action='store_true', help='open the PyBullet GUI')
    parser.add_argument('--no-snapshots', action='store_true',
                        help='skip the per-step PNG snapshots (faster)')
    parser.add_argument('--camera-rate', type=float, default=None,
                        help='Hz of the simulated camera on camera/image (default: the '
                        "executor's camera_rate, 2; 0 = off, as the benchmarks run it)")
    parser.add_argument('--timeout', type=float, default=600.0,
                        help='give up after this many seconds (default 600)')
    parser.add_argument('--state-dir', default='',
                        help='durable node state (the preference history) for this run '
                        '(default: a fresh <run folder>/state, so every run starts from the '
                        'example summary; give a fixed folder to keep a profile across runs)')
    parser.add_argument('--verbose', action='store_true',
                        help="also show the nodes' own INFO logs (default: warnings only, so "
                        'the timeline reads on its own; --interactive always shows them)')
    try:
        companions, ros_argv = take_companions(argv, record=True)
    except ValueError as exc:
        parser.error(str(exc))
    options = parser.parse_args(remove_ros_args(['planner-demo'] + ros_argv)[1:])
    options.companions, options.ros_argv = companions, ros_argv
    return options


def ros_overrides(options: argparse.Namespace, examples_path: str, scene: str,
                  folder: str, steps_dir: str, state_dir: str) -> List[str]:
    """Return the ROS arguments the demo's options set on every node (after the params)."""
    args = ['--ros-args', '-p', f'backend:={options.backend}',
            '-p', f'examples_file:={examples_path}', '-p', f'gui:={str(options.gui).lower()}',
            '-p', f'state_dir:={state_dir}']
    if not options.interactive:   # the executor photographs the final state as it stops
        args += ['-p', f'final_snapshot_dir:={folder}']
    if scene:
        args += ['-p', f'scene_file:={scene}']
    if steps_dir:
        args += ['-p', f'snapshot_dir:={steps_dir}']
    if options.camera_rate is not None:
        args += ['-p', f'camera_rate:={float(options.camera_rate)}']
    if not (options.verbose or options.interactive):
        args += ['--log-level', 'warn']
    return args


def prepare(options: argparse.Namespace) -> DemoRun:
    """Make the run folder and the graph's ROS arguments for `options`."""
    examples_path = config_path(options.examples, 'examples')
    spec = load_examples(examples_path)
    folder = options.out or default_run_dir()
    skip_steps = options.no_snapshots or options.interactive
    steps_dir = '' if skip_steps else os.path.join(folder, 'steps')
    os.makedirs(folder, exist_ok=True)
    state_dir = os.path.abspath(options.state_dir or os.path.join(folder, 'state'))
    ros_args = graph_args(options.ros_argv, extra=ros_overrides(
        options, examples_path, spec['scene'], os.path.abspath(folder), steps_dir, state_dir))
    return DemoRun(folder, spec['demo'], ros_args)
