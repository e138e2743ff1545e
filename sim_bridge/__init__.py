"""PyBullet world and pick-and-place skill for the tidying planner (no rclpy)."""

from sim_bridge.spec import (
                             ObjectSpec,
                             ReceptacleSpec,
                             SceneError,
                             SceneSpec,
                             load_scene,
                             scene_from_names,
)
from sim_bridge.world import REASONS, SkillResult, World

__all__ = ['load_scene', 'ObjectSpec', 'REASONS', 'ReceptacleSpec', 'scene_from_names',
           'SceneError', 'SceneSpec', 'SkillResult', 'World']
