"""Bodies of a world from a SceneSpec: physics settings, plane, table, robot, receptacles, objects.

`Scene` is the state every part of the world shares: the world's client id, the robot's body id
and the bodies, specs and shapes of the objects and receptacles.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List

import numpy as np
import pybullet as pb
import pybullet_data

from sim_bridge import shapes
from sim_bridge.panda import DT, FINGER_OPEN, FINGERS, HOME_Q, PANDA_URDF
from sim_bridge.spec import ObjectSpec, ReceptacleSpec, SceneSpec, receptacle_local


@dataclass
class Scene:
    """The bodies of one world and the client they live in."""

    client: int
    spec: SceneSpec
    plane: int
    table: int
    robot: int
    receptacles: Dict[str, ReceptacleSpec]
    objects: Dict[str, ObjectSpec]
    receptacle_bodies: Dict[str, int]
    bodies: Dict[str, int]                        # object name -> body id
    geometry: Dict[str, shapes.ObjectGeometry]
    clouds: Dict[str, np.ndarray]                 # points filling each object, body frame
    object_names: List[str]
    receptacle_names: List[str]


def use_pybullet_data(client: int) -> None:
    """Let `client` load the URDFs shipped with pybullet (plane, Panda)."""
    pb.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=client)


def build_scene(client: int, spec: SceneSpec) -> Scene:
    """Set up the physics of `client` and build the table, robot and all of `spec` in it.

    The robot starts at home with its fingers open; nothing is stepped yet.
    """
    use_pybullet_data(client)
    pb.setPhysicsEngineParameter(fixedTimeStep=DT, numSolverIterations=60,
                                 deterministicOverlappingPairs=1, physicsClientId=client)
    pb.setGravity(0, 0, -9.81, physicsClientId=client)
    pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=client)
    plane = pb.loadURDF('plane.urdf', (0, 0, -0.45), physicsClientId=client)
    table = shapes.build_table(client)
    robot = pb.loadURDF(PANDA_URDF, (0, 0, 0), useFixedBase=True,
                        flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=client)
    for j, q in enumerate(HOME_Q):
        pb.resetJointState(robot, j, q, physicsClientId=client)
    for j in FINGERS:
        pb.resetJointState(robot, j, FINGER_OPEN, physicsClientId=client)
        pb.changeDynamics(robot, j, lateralFriction=1.5, spinningFriction=0.02,
                          frictionAnchor=0, physicsClientId=client)
    rec_bodies = {r.name: shapes.build_receptacle(client, r) for r in spec.receptacles}
    bodies = {o.name: shapes.build_object(client, o, _surface_under(o, spec.receptacles))
              for o in spec.objects}
    geometry = {o.name: shapes.object_geometry(o) for o in spec.objects}
    return Scene(
        client=client, spec=spec, plane=plane, table=table, robot=robot,
        receptacles={r.name: r for r in spec.receptacles},
        objects={o.name: o for o in spec.objects},
        receptacle_bodies=rec_bodies, bodies=bodies, geometry=geometry,
        clouds={n: shapes.point_cloud(g) for n, g in geometry.items()},
        object_names=[o.name for o in spec.objects],
        receptacle_names=[r.name for r in spec.receptacles])


def _surface_under(obj: ObjectSpec, receptacles: List[ReceptacleSpec]) -> float:
    """Return the height an object starts on: the floor of the last receptacle it is over."""
    surface = 0.0
    for rec in receptacles:
        lx, ly = receptacle_local(rec, *obj.position)
        if abs(lx) < rec.inner[0] / 2 and abs(ly) < rec.inner[1] / 2:
            surface = shapes.floor_top(rec)
    return surface
