"""The layout holds: dependencies point one way, and no module or function outgrows its room.

Layers (a module may import only what its row allows; lazy imports inside functions count):
- `core` (types, protocols, errors, LLM layer, prompts, planners, language): only `core`;
- `gate` and `runtime` (the ROS-free loop logic): `core` and themselves, not each other;
- `sim_bridge` (the PyBullet world): nothing of planner_pkg;
- `evaluation` (the benchmark harness): `core`, `gate`, `runtime`;
- `nodes` (thin ROS shells): `core`, `gate`, `runtime`, `sim_bridge`;
- `tools` (demo, benchmarks, probes, calibration): anything.
ROS packages (rclpy, messages, ament) are for `nodes` and `tools` only; `core` may ask the
ament index where its config files are installed (`core/resources.py`, lazily).
"""

import ast
import os
from typing import Dict, Iterator, List, Set, Tuple

from rosenv import REPO

ALLOWED: Dict[str, Set[str]] = {
    'core': {'core'},
    'gate': {'core', 'gate'},
    'runtime': {'core', 'runtime'},
    'sim_bridge': {'sim_bridge'},
    'evaluation': {'core', 'gate', 'runtime', 'evaluation'},
    'nodes': {'core', 'gate', 'runtime', 'nodes', 'sim_bridge'},
    'tools': {'core', 'gate', 'runtime', 'nodes', 'sim_bridge', 'evaluation', 'tools'},
}
ROS = ('rclpy', 'planner_msgs', 'std_msgs', 'rcl_interfaces', 'launch', 'launch_ros',
       'sensor_msgs', 'geometry_msgs', 'visualization_msgs', 'diagnostic_msgs', 'tf2_msgs')
ROS_ALLOWED = {'nodes', 'tools'}
MAX_FILE_LINES = 400
MAX_FUNCTION_LINES = 60


def source_files() -> Iterator[Tuple[str, str]]:
    """Yield (layer, path) for every Python file of planner_pkg and sim_bridge."""
    for top in ('planner_pkg', 'sim_bridge'):
        for folder, _, files in os.walk(os.path.join(REPO, top)):
            for name in sorted(files):
                if not name.endswith('.py'):
                    continue
                path = os.path.join(folder, name)
                parts = os.path.relpath(path, REPO).split(os.sep)
                if top == 'sim_bridge':
                    yield 'sim_bridge', path
                elif len(parts) > 2:
                    yield parts[1], path


def imported_modules(path: str) -> Iterator[Tuple[int, str]]:
    """Yield (line, module) for every import in the file, nested ones included."""
    with open(path, encoding='utf-8') as handle:
        tree = ast.parse(handle.read(), path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.lineno, node.module


def layer_of(module: str) -> str:
    """Return the layer an absolute module name belongs to ('' for third-party modules)."""
    parts = module.split('.')
    if parts[0] == 'sim_bridge':
        return 'sim_bridge'
    if parts[0] == 'planner_pkg' and len(parts) > 1:
        return parts[1]
    return ''


def test_every_file_belongs_to_a_known_layer():
    unknown = sorted({layer for layer, _ in source_files()} - set(ALLOWED))
    assert not unknown, f'planner_pkg has folders outside the layout: {unknown}'


def test_dependencies_point_one_way():
    wrong: List[str] = []
    for layer, path in source_files():
        for line, module in imported_modules(path):
            target = layer_of(module)
            if target and target not in ALLOWED[layer]:
                wrong.append(f'{os.path.relpath(path, REPO)}:{line} ({layer}) imports {module}')
            if module.split('.')[0] in ROS and layer not in ROS_ALLOWED:
                wrong.append(f'{os.path.relpath(path, REPO)}:{line} ({layer}) imports ROS '
                             f'package {module}')
    assert not wrong, '\n'.join(wrong)


def test_the_direction_check_catches_an_upward_import(tmp_path):
    bad = tmp_path / 'bad.py'
    bad.write_text('def f():\n    from planner_pkg.nodes.common import STATE_QOS\n')
    targets = [layer_of(m) for _, m in imported_modules(str(bad))]
    assert targets == ['nodes'] and 'nodes' not in ALLOWED['core']


def _long_functions(path: str) -> Iterator[Tuple[str, int]]:
    with open(path, encoding='utf-8') as handle:
        tree = ast.parse(handle.read(), path)
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            length = node.end_lineno - node.lineno + 1
            if length > MAX_FUNCTION_LINES:
                yield node.name, length


def test_no_module_over_the_size_limit():
    big = []
    for _, path in source_files():
        with open(path, encoding='utf-8') as handle:
            count = sum(1 for _ in handle)
        if count > MAX_FILE_LINES:
            big.append(f'{os.path.relpath(path, REPO)}: {count} lines')
    assert not big, (f'modules over {MAX_FILE_LINES} lines (split them by concept):\n'
                     + '\n'.join(big))


def test_no_function_over_the_size_limit():
    long = [f'{os.path.relpath(path, REPO)}: {name} is {length} lines'
            for _, path in source_files() for name, length in _long_functions(path)]
    assert not long, (f'functions over {MAX_FUNCTION_LINES} lines:\n' + '\n'.join(long))
