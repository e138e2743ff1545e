"""What sim_bridge.world_view extracts of a PyBullet world for viewers (no ROS).

Joint names, shapes and sizes against the scene spec, link poses against PyBullet's own
forward kinematics, the URDF's mesh paths, the camera's intrinsics against PyBullet's
projection, and the tap's throttling (a fake clock).
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as pb
import pytest

from sim_bridge import World, shapes
from sim_bridge.render import VIEWS, _project
from sim_bridge.world_tap import Camera, WorldTap
from sim_bridge.world_view import Pose, WorldView, camera_matrix, urdf_text

SCENE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'config',
                     'scenes', 'living_room.yaml')
CONTRACT_JOINTS = tuple(f'panda_joint{i}' for i in range(1, 8)) + ('panda_finger_joint1',
                                                                    'panda_finger_joint2')


@pytest.fixture(scope='module')
def world():
    w = World.from_file(SCENE, seed=0)
    yield w
    w.close()


def test_joints_are_the_urdf_names_and_the_simulator_positions(world):
    view = WorldView(world)
    joints = view.joints()
    assert joints.names == CONTRACT_JOINTS
    assert len(joints.positions) == len(joints.velocities) == 9
    q = [s[0] for s in pb.getJointStates(world.robot, [0, 1, 2, 3, 4, 5, 6, 9, 10],
                                         physicsClientId=world.client)]
    assert joints.positions == pytest.approx(q)
    assert joints.positions[7] == pytest.approx(0.04, abs=0.002)   # fingers open at start


def test_link_poses_chain_up_to_pybullet_forward_kinematics(world):
    view = WorldView(world)
    links = view.link_poses()
    assert view.base_link == 'panda_link0' and view.link_parent['panda_link1'] == 'panda_link0'
    assert view.link_parent['panda_leftfinger'] == 'panda_hand'
    # The grasp point's pose as the skill sees it equals the link frame we publish.
    grasp, _yaw, _q = world.motion.ee_pose()
    assert links['panda_grasptarget'].position == pytest.approx(grasp, abs=1e-6)
    # Relative poses composed from the base give back every world pose.
    rel = view.relative_links(links)
    for name in view.link_names:
        chain, frame = [], name
        while frame != view.base_link:
            chain.append(rel[frame])
            frame = view.link_parent[frame]
        pose = links[view.base_link]
        for step in reversed(chain):
            p, q = pb.multiplyTransforms(pose.position, pose.orientation, step.position,
                                         step.orientation)
            pose = Pose(tuple(p), tuple(q))
        assert pose.position == pytest.approx(links[name].position, abs=1e-6), name


def _expected_size(obj):
    if obj.shape == 'box':
        return tuple(obj.size)
    if obj.shape == 'cylinder':
        return (2 * obj.size[0], 2 * obj.size[0], obj.size[1])
    if obj.shape == 'sphere':
        return (2 * obj.size[0],) * 3
    low, high = shapes.local_bounds(shapes.object_geometry(obj).parts)
    return tuple(high - low)


def test_items_have_the_specs_shapes_sizes_and_colours(world):
    items = WorldView(world).items()
    spec = world.spec
    assert [i.name for i in items] == ([r.name for r in spec.receptacles]
                                       + [o.name for o in spec.objects])
    shapes_seen = set()
    for obj in spec.objects:
        item = next(i for i in items if i.kind == 'object' and i.name == obj.name)
        want = obj.shape if obj.shape != 'compound' else 'box'
        assert item.shape == want, obj.name
        assert item.size == pytest.approx(_expected_size(obj)), obj.name
        assert item.colour == tuple(obj.colour)
        shapes_seen.add(obj.shape)
    assert {'box', 'cylinder', 'sphere', 'compound'} <= shapes_seen  # the scene covers all
    for rec in spec.receptacles:
        item = next(i for i in items if i.kind == 'receptacle' and i.name == rec.name)
        assert item.shape == 'box'
        assert item.size[:2] == pytest.approx(tuple(v + 2 * shapes.WALL_THICKNESS
                                                    for v in rec.inner))
        assert item.size[2] == pytest.approx(rec.floor + shapes.FLOOR_THICKNESS + rec.wall)
        assert item.colour[:3] == tuple(rec.colour[:3]) and item.colour[3] < 1.0


def test_receptacle_and_object_poses_come_from_the_simulator(world):
    view = WorldView(world)
    for rec in world.spec.receptacles:
        pose = view.receptacle_poses()[rec.name]
        assert pose.position[:2] == pytest.approx(rec.position, abs=1e-6)
        yaw = pb.getEulerFromQuaternion(pose.orientation)[2]
        assert math.cos(yaw - rec.yaw) == pytest.approx(1.0)
    exported = world.export_poses()
    for name, pose in view.object_poses().items():
        assert pose.position == pytest.approx(exported[name]['position'])


def test_urdf_meshes_are_absolute_files_that_exist(world):
    text = WorldView(world).urdf()
    root = ET.fromstring(text)
    meshes = [m.get('filename') for m in root.iter('mesh')]
    assert meshes and all(m.startswith('file:///') for m in meshes)
    assert all(os.path.isfile(m[len('file://'):]) for m in meshes)
    view = WorldView(world)
    links = {link.get('name') for link in root.iter('link')}
    assert set(view.link_names) | {view.base_link} <= links
    assert set(CONTRACT_JOINTS) <= {j.get('name') for j in root.iter('joint')}


def test_urdf_with_a_missing_mesh_is_a_clear_error(tmp_path):
    path = tmp_path / 'robot.urdf'
    path.write_text('<robot name="r"><link name="a"><visual><geometry>'
                    '<mesh filename="package://meshes/none.obj"/></geometry></visual></link>'
                    '</robot>', encoding='utf-8')
    with pytest.raises(ValueError, match='none.obj'):
        urdf_text(str(path))


@pytest.mark.parametrize('width,height,fov', [(160, 120, 50.0), (200, 90, 35.0)])
def test_camera_image_size_and_intrinsics_match_pybullets_projection(world, width, height,
                                                                     fov):
    view = WorldView(world)
    image = view.render(width, height, fov)
    assert (image.width, image.height) == (width, height)
    assert len(image.rgb) == width * height * 3
    assert len(set(image.rgb[::97])) > 3          # a picture, not one flat colour
    fx, _, cx, _, fy, cy = image.k[:6]
    assert image.k == pytest.approx(camera_matrix(width, height, fov))
    eye, target, up = VIEWS['front']
    v = pb.computeViewMatrix(eye, target, up)
    p = pb.computeProjectionMatrixFOV(fov, width / height, 0.05, 6.0)
    rot = np.array(pb.getMatrixFromQuaternion(image.pose.orientation)).reshape(3, 3)
    for point in [(0.5, 0.2, 0.05), (0.3, -0.3, 0.0), (0.6, 0.0, 0.2)]:
        x, y, z = rot.T @ (np.array(point) - np.array(image.pose.position))  # optical frame
        assert z > 0
        u, w = _project(point, v, p, width, height)
        assert (fx * x / z + cx, fy * y / z + cy) == pytest.approx((u, w), abs=0.5)


def test_bad_camera_parameters_are_refused(world):
    view = WorldView(world)
    with pytest.raises(ValueError, match='fov'):
        view.render(100, 100, 0.0)
    with pytest.raises(ValueError, match='view'):
        view.render(100, 100, 50.0, view='side')


class Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


def test_tap_samples_at_the_state_rate_and_renders_only_at_the_camera_rate():
    with World.from_file(SCENE, seed=0) as w:
        clock = Clock()
        tap = WorldTap(w, state_rate=25.0, camera_rate=2.0, camera=Camera(64, 48, 50.0),
                       clock=clock)
        assert tap.latest().sample is None
        for _ in range(240):           # one simulated second, 5 ms of wall clock a step
            w.motion.step('test')
            clock.now += 0.005
        latest = tap.latest()
        assert 29 <= latest.sample_count <= 31     # 25 Hz over 1.2 s of wall clock
        assert latest.image_count == 3             # at 0, 0.5 and 1.0 s
        assert latest.image.width == 64 and latest.sample.sim_time == pytest.approx(
            w.sim_time, abs=0.05)
        before = latest.sample_count
        after = tap.refresh()
        assert after.sample_count == before + 1 and after.image_count == latest.image_count + 1
        assert set(after.placements) == set(w.object_names)


def test_a_slow_render_lowers_the_camera_rate_to_its_budget(monkeypatch):
    with World.from_file(SCENE, seed=0) as w:
        clock = Clock()
        tap = WorldTap(w, state_rate=0.0, camera_rate=2.0, camera=Camera(32, 24, 50.0),
                       clock=clock, camera_budget=0.1)
        render = tap.view.render

        def slow_render(*args):
            clock.now += 0.2               # a render taking 0.2 s of wall clock
            return render(*args)

        monkeypatch.setattr(tap.view, 'render', slow_render)
        for _ in range(400):           # 10 s of wall clock at 25 ms a step, renders aside
            w.motion.step('test')
            clock.now += 0.025
        # 0.2 s at most a tenth of the time: one render every 2 s, not every 0.5 s.
        assert 4 <= tap.latest().image_count <= 6
    with pytest.raises(ValueError, match='camera_budget'):
        WorldTap(w, camera_budget=0.0)


def test_tap_with_the_camera_off_never_renders():
    with World.from_file(SCENE, seed=0) as w:
        tap = WorldTap(w, state_rate=0.0, camera_rate=0.0, clock=Clock())
        for _ in range(50):
            w.motion.step('test')
        assert tap.latest().sample_count == 0 and tap.latest().image is None
        assert tap.refresh().sample_count == 1 and tap.latest().image is None
    with pytest.raises(ValueError, match='rates'):
        WorldTap(w, state_rate=-1.0)
