"""Which test modules need ROS 2: the ones whose imports reach a ROS package.

The Python 3.10 CI leg (`make test-py310`) runs only the ROS-free tests, selected with
`-m "not ros"`; conftest.py marks every test of a module that needs ROS with `ros`. The
decision follows the module's imports, and those of the project's own modules it imports
(test helpers, planner_pkg, sim_bridge), through every level. A test that needs ROS some other
way (a function-local import in a helper, a child process) fails loudly in that leg, never
silently; its module then says `pytestmark = pytest.mark.ros`, which counts too.
"""

from __future__ import annotations

import ast
import functools
import os
from typing import FrozenSet, Optional

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TEST_DIR = os.path.join(REPO, 'test')
LOCAL_ROOTS = ('planner_pkg', 'sim_bridge')
ROS_MODULES = frozenset({'rclpy', 'domain_coordinator', 'launch', 'launch_ros', 'ros2cli',
                         'rosidl_runtime_py', 'ament_index_python', 'rosbag2_py', 'colcon',
                         'catkin_pkg'})
ROS_SUFFIXES = ('_msgs', '_srvs', '_interfaces')


def is_ros_module(name: str) -> bool:
    """Return True when the top-level module `name` comes from ROS 2."""
    top = name.split('.')[0]
    return top in ROS_MODULES or top.endswith(ROS_SUFFIXES)


def _module_file(name: str) -> Optional[str]:
    """Return the source file of a project module (a test helper or a local package)."""
    parts = name.split('.')
    roots = [TEST_DIR] if len(parts) == 1 else []
    if parts[0] in LOCAL_ROOTS:
        roots.append(REPO)
    for root in roots:
        base = os.path.join(root, *parts)
        for path in (base + '.py', os.path.join(base, '__init__.py')):
            if os.path.isfile(path):
                return path
    return None


OPTIONAL = {'ImportError', 'ModuleNotFoundError'}


def _guards_import(node: ast.Try) -> bool:
    """Return True for `try: ... except ImportError:` (an optional import)."""
    for handler in node.handlers:
        caught = handler.type
        names = caught.elts if isinstance(caught, ast.Tuple) else [caught]
        if any(isinstance(n, ast.Name) and n.id in OPTIONAL for n in names):
            return True
    return False


def _walk(nodes, at_import: bool):
    """Yield the import statements of `nodes`, leaving out optional ones.

    With `at_import`, only what runs when the module is imported: function bodies are left out.
    """
    for node in nodes:
        if isinstance(node, ast.Try) and _guards_import(node):
            yield from _walk(node.handlers + node.orelse + node.finalbody, at_import)
            continue
        if at_import and isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            continue
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
        yield from _walk(ast.iter_child_nodes(node), at_import)


@functools.lru_cache(maxsize=None)
def _imports(path: str, at_import: bool) -> FrozenSet[str]:
    """Return the modules `path` imports (a `from a import b` gives a and a.b)."""
    with open(path, encoding='utf-8') as stream:
        tree = ast.parse(stream.read(), path)
    names = set()
    for node in _walk(tree.body, at_import):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif node.module and not node.level:
            names.add(node.module)
            names.update(f'{node.module}.{alias.name}' for alias in node.names)
    return frozenset(names)


def _marked_ros(path: str) -> bool:
    """Return True when the module assigns a `pytestmark` that names the `ros` mark."""
    with open(path, encoding='utf-8') as stream:
        tree = ast.parse(stream.read(), path)
    for node in tree.body:
        if (isinstance(node, ast.Assign)
                and any(isinstance(t, ast.Name) and t.id == 'pytestmark' for t in node.targets)):
            value = node.value
            marks = value.elts if isinstance(value, (ast.List, ast.Tuple)) else [value]
            if any(isinstance(m, ast.Attribute) and m.attr == 'ros' for m in marks):
                return True
    return False


@functools.lru_cache(maxsize=None)
def needs_ros(path: str) -> bool:
    """Return True when the test module at `path` needs ROS 2.

    A module that says so (`pytestmark = pytest.mark.ros`) does. Otherwise every import of
    the test module counts (its tests' own function-local ones too); of the project modules it
    reaches, what runs at their import. Optional imports (guarded by `except ImportError`) do
    not count.
    """
    if _marked_ros(path):
        return True
    seen, todo = set(), [(os.path.abspath(path), False)]
    while todo:
        current, at_import = todo.pop()
        if current in seen:
            continue
        seen.add(current)
        for name in _imports(current, at_import):
            if is_ros_module(name):
                return True
            found = _module_file(name)
            if found is not None:
                todo.append((found, True))
    return False
