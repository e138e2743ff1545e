"""PyBullet world and pick-and-place skill for the tidying planner (no rclpy).

Importing the package is cheap: the scene format (`spec`) and the in-memory `FakeWorld` load
without pybullet; `World`, `SkillResult` and `REASONS` import pybullet on first use.
"""

from importlib import import_module
from typing import Any

from sim_bridge.spec import (
    ObjectSpec,
    ReceptacleSpec,
    SceneError,
    SceneSpec,
    load_scene,
    scene_from_names,
)

__all__ = ['FakeWorld', 'load_scene', 'ObjectSpec', 'PHASES', 'REASONS', 'ReceptacleSpec',
           'scene_from_names', 'SceneError', 'SceneSpec', 'SkillResult', 'World']

_LAZY = {'World': 'sim_bridge.world', 'SkillResult': 'sim_bridge.world',
         'REASONS': 'sim_bridge.world', 'PHASES': 'sim_bridge.world',
         'FakeWorld': 'sim_bridge.fake_world'}


def __getattr__(name: str) -> Any:
    """Import `World` and friends on first use, so scene files load without pybullet."""
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f'module {__name__!r} has no attribute {name!r}')
    value = getattr(import_module(module), name)
    globals()[name] = value
    return value
