"""The world parameters the executor (`arm:=internal`) and `sim_arm` share, and building it."""

from __future__ import annotations

from typing import Any, Dict

from planner_pkg.core.protocols import World
from planner_pkg.core.resources import config_path
from planner_pkg.nodes.parameters import ParamSpec

WORLD_PARAMS = [
    ParamSpec('sim', 'pybullet', 'World to drive: pybullet (sim_bridge.World) or fake '
              '(in-memory, for tests).', choices=('pybullet', 'fake')),
    ParamSpec('scene_file', 'living_room', 'Scene file: a path, or a name under '
              'config/scenes/ of the installed package (used when objects is empty).'),
    ParamSpec('objects', [], 'Object names for a generated scene (overrides scene_file).',
              kind='string_array'),
    ParamSpec('receptacles', [], 'Receptacle names for a generated scene (with objects).',
              kind='string_array'),
    ParamSpec('seed', 0, 'Random seed of the simulated world.', low=0, high=2 ** 31 - 1),
    ParamSpec('gui', False, 'Open the PyBullet GUI instead of headless DIRECT mode.'),
    ParamSpec('fake_step_time', 0.05, 'Seconds one step takes in the fake world.',
              low=0.0, high=600.0),
]


def make_world(values: Dict[str, Any]) -> World:
    """Build the world the parameters describe (pybullet is imported only for `pybullet`).

    The fake world built from a scene file keeps the receptacles' capacities, so it reports
    `receptacle_full` as the PyBullet world does.
    """
    import sim_bridge

    objects, receptacles = list(values['objects']), list(values['receptacles'])
    if values['sim'] == 'fake':
        capacity: Dict[str, int] = {}
        if not objects:
            spec = sim_bridge.load_scene(config_path(values['scene_file'], 'scenes'))
            objects = [o.name for o in spec.objects]
            receptacles = [r.name for r in spec.receptacles]
            capacity = {r.name: r.capacity for r in spec.receptacles}
        return sim_bridge.FakeWorld(objects, receptacles, step_time=values['fake_step_time'],
                                    capacity=capacity)
    if objects:
        return sim_bridge.World.from_names(objects, receptacles, seed=values['seed'],
                                           gui=values['gui'])
    return sim_bridge.World.from_file(config_path(values['scene_file'], 'scenes'),
                                      seed=values['seed'], gui=values['gui'])
