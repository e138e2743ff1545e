"""Tests of the PyBullet world and its pick-and-place skill (fixed seeds, DIRECT mode)."""

import math
import os
import random

import numpy as np
from PIL import Image
import pybullet as pb
import pytest

from planner_pkg.tools import bench_sim as bench
from sim_bridge import ObjectSpec, ReceptacleSpec, SceneSpec, World, load_scene
from sim_bridge.spec import guess_object, scene_from_names

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIVING_ROOM = os.path.join(ROOT, 'config', 'scenes', 'living_room.yaml')


def small_scene(**extra) -> SceneSpec:
    objects = [ObjectSpec('toy block', 'box', (0.05, 0.045, 0.05), (0.9, 0.1, 0.1, 1.0), 0.1,
                          position=(0.45, 0.12)),
               ObjectSpec('apple', 'sphere', (0.03,), (0.8, 0.1, 0.1, 1.0), 0.12,
                          position=(0.45, -0.12))]
    objects += extra.get('objects', [])
    receptacles = [ReceptacleSpec('tray', 'tray', position=(0.0, 0.6), yaw=math.pi / 2,
                                  inner=(0.28, 0.40), wall=0.025),
                   ReceptacleSpec('bin', 'bin', position=(0.0, -0.6), yaw=-math.pi / 2,
                                  inner=(0.28, 0.38), wall=0.08,
                                  capacity=extra.get('capacity', 0))]
    return SceneSpec(objects, receptacles, 'small')


@pytest.fixture
def world():
    w = World(small_scene(), seed=0)
    yield w
    w.close()


def test_successful_placement_is_read_back_from_physics(world):
    assert world.where('toy block') is None
    result = world.pick_and_place('toy block', 'tray')
    assert result.success and result.reason == 'placed'
    assert result.sim_time > 1.0 and result.wall_time > 0.0
    assert world.where('toy block') == 'tray'
    assert world.is_at_rest('toy block')
    assert world.placements() == {'toy block': 'tray', 'apple': None}


def test_repick_from_a_receptacle(world):
    assert world.pick_and_place('apple', 'bin').success
    assert world.where('apple') == 'bin'
    moved = world.pick_and_place('apple', 'tray')
    assert moved.success, moved
    assert world.where('apple') == 'tray'
    again = world.pick_and_place('apple', 'tray')
    assert again.success and again.reason == 'already_there' and again.sim_time == 0.0


def test_unknown_names_are_reported_not_raised(world):
    assert world.pick_and_place('unicorn', 'tray').reason == 'unknown_object'
    bad = world.pick_and_place('apple', 'fridge')
    assert not bad.success and bad.reason == 'unknown_receptacle'


def test_unreachable_object():
    far = ObjectSpec('far ball', 'sphere', (0.03,), position=(0.88, 0.0))
    with World(small_scene(objects=[far]), seed=0) as w:
        result = w.pick_and_place('far ball', 'tray')
        assert not result.success and result.reason == 'unreachable'
        assert result.sim_time == 0.0   # judged before the arm moved


def test_grasp_failed_on_an_object_too_heavy_to_lift():
    heavy = ObjectSpec('anvil', 'box', (0.05, 0.05, 0.05), mass=25.0, position=(0.55, 0.0))
    with World(small_scene(objects=[heavy]), seed=0) as w:
        start = pb.getBasePositionAndOrientation(w.body_id('anvil'), physicsClientId=w.client)
        result = w.pick_and_place('anvil', 'tray')
        assert not result.success and result.reason == 'grasp_failed'
        assert result.sim_time > 0.5    # it really tried
        end = pb.getBasePositionAndOrientation(w.body_id('anvil'), physicsClientId=w.client)
        assert math.dist(start[0][:2], end[0][:2]) < 0.03


def test_dropped_when_the_object_slips_during_the_carry(world):
    def make_heavy(w, phase):
        if phase == 'carry':
            pb.changeDynamics(w.body_id('toy block'), -1, mass=30.0, physicsClientId=w.client)

    world.add_step_hook(make_heavy)
    result = world.pick_and_place('toy block', 'tray')
    assert not result.success and result.reason == 'dropped'
    assert world.where('toy block') is None


def test_receptacle_full_by_capacity():
    with World(small_scene(capacity=1), seed=0) as w:
        assert w.pick_and_place('apple', 'bin').success
        result = w.pick_and_place('toy block', 'bin')
        assert not result.success and result.reason == 'receptacle_full'
        assert result.sim_time == 0.0


def test_success_check_rejects_an_object_that_bounced_out(world):
    body = world.body_id('apple')
    rec = world.receptacles['tray']
    # Drop the ball onto the tray's rim with a sideways push so that it ends up on the table.
    rim = (rec.position[0] - 0.05, rec.position[1] - rec.inner[0] / 2 - 0.006, 0.10)
    pb.resetBasePositionAndOrientation(body, rim, (0, 0, 0, 1), physicsClientId=world.client)
    pb.resetBaseVelocity(body, (0.0, -0.6, 0.0), physicsClientId=world.client)
    assert not world.settle_and_check('apple', 'tray')
    assert world.where('apple') is None
    # The same check accepts the ball once it lies inside.
    inside = (rec.position[0], rec.position[1], 0.06)
    pb.resetBasePositionAndOrientation(body, inside, (0, 0, 0, 1), physicsClientId=world.client)
    pb.resetBaseVelocity(body, (0, 0, 0), physicsClientId=world.client)
    assert world.settle_and_check('apple', 'tray')


def test_clients_are_separate_and_deterministic():
    a, b = World(small_scene(), seed=0), World(small_scene(), seed=0)
    try:
        assert a.client != b.client
        ra, rb = a.pick_and_place('toy block', 'bin'), b.pick_and_place('toy block', 'bin')
        assert ra.success and rb.success and ra.sim_time == rb.sim_time
        pa = pb.getBasePositionAndOrientation(a.body_id('toy block'), physicsClientId=a.client)
        pc = pb.getBasePositionAndOrientation(b.body_id('toy block'), physicsClientId=b.client)
        assert pa == pc
    finally:
        a.close()
        b.close()


def test_tricky_shapes_of_the_living_room_scene(tmp_path):
    with World.from_file(LIVING_ROOM, seed=0) as w:
        assert 'toy airplane' in w.object_names and 'apple' in w.object_names
        assert 3 <= len(w.receptacle_names) <= 4
        before = w.snapshot(str(tmp_path / 'before.png'), 'front')
        assert w.pick_and_place('toy airplane', 'storage box').success
        assert w.pick_and_place('apple', 'fruit bowl').success
        top = w.snapshot(str(tmp_path / 'top.png'), 'top')
        assert w.where('toy airplane') == 'storage box' and w.where('apple') == 'fruit bowl'
    for path in (before, top):
        img = Image.open(path)
        assert img.size == (800, 600)
        pixels = np.asarray(img.convert('RGB').resize((80, 60))).reshape(-1, 3)
        assert len({tuple(p) for p in pixels}) > 50


def test_scene_from_names_builds_labelled_primitives():
    spec = scene_from_names(['toy airplane', 'apple', 'book', 'water bottle', 'Lego brick'],
                            ['storage box', 'shelf', 'recycling bin'], seed=2)
    kinds = {r.name: r.kind for r in spec.receptacles}
    assert kinds == {'storage box': 'box', 'shelf': 'shelf', 'recycling bin': 'bin'}
    shapes = {o.name: o.shape_class for o in spec.objects}
    assert shapes['toy airplane'] == 'airplane' and shapes['apple'] == 'sphere'
    assert shapes['water bottle'] == 'cylinder' and shapes['book'] == 'box'
    pos = [o.position for o in spec.objects]
    assert min(math.dist(p, q) for i, p in enumerate(pos) for q in pos[i + 1:]) > 0.1
    assert len({o.colour for o in spec.objects}) == len(spec.objects)
    assert guess_object("Rubik's cube").shape == 'box'


def test_from_names_world_and_gif(tmp_path):
    with World.from_names(['banana', 'toy car'], ['tray', 'box'], seed=1) as w:
        assert w.object_names == ['banana', 'toy car']
        w.start_recording('top', every_s=0.5)
        assert w.pick_and_place('banana', 'box').success
        gif = w.save_gif(str(tmp_path / 'run.gif'))
    img = Image.open(gif)
    assert img.n_frames >= 5


def test_scene_file_loads_and_validates(tmp_path):
    spec = load_scene(LIVING_ROOM)
    assert spec.name == 'living_room' and len(spec.objects) >= 8
    bad = tmp_path / 'bad.yaml'
    bad.write_text('objects:\n- {name: a, shape: blob}\nreceptacles: []\n')
    with pytest.raises(ValueError, match='unknown shape'):
        load_scene(str(bad))


# --- reliability fixes (issue 5) ------------------------------------------------------------

def test_three_large_objects_share_one_tray():
    """A 0.42 x 0.30 m tray takes a toy airplane, a toy car and a paperback (true outlines)."""
    spec = scene_from_names(['toy airplane', 'toy car', 'book'], ['tray'], seed=0)
    assert spec.receptacles[0].inner == (0.30, 0.42)
    with World(spec, seed=0) as w:
        for name in w.object_names:
            result = w.pick_and_place(name, 'tray')
            assert result.success, (name, result)
        assert set(w.placements().values()) == {'tray'}


def test_long_carry_keeps_the_arm_in_its_home_posture(world):
    """A carry from one side of the base to the other stays in one arm configuration."""
    a, b = (0.0, -0.55, 0.12), (-0.1, 0.6, 0.06)
    kin, paths = world.kinematics, world.paths
    to_a = paths.transit(world.motion.ee_pose(), (a, kin.comfortable(0.0, -math.pi / 2)), None)
    assert to_a is not None
    plan = paths.transit(to_a[-1], (b, kin.comfortable(0.3, math.atan2(b[1], b[0]))))
    assert plan is not None
    assert math.dist(kin.fk(plan[-1][2])[0], b) < 0.006
    q_end = plan[-1][2]
    assert abs(q_end[0] - math.atan2(0.6, -0.1)) < 1.0 and abs(q_end[2]) < 1.0
    steps = [max(abs(a - b) for a, b in zip(p[2], q[2])) for p, q in zip(plan, plan[1:])]
    assert max(steps) < 0.6


def test_ik_recovers_from_a_twisted_seed(world):
    """A seed where joints 0 and 2 trade places still gives a sane solution."""
    twisted = [2.9, 0.2, -2.2, -2.0, 0.0, 2.2, 0.8]
    q = world.kinematics.ik((0.45, 0.3, 0.05), 0.5, twisted)
    assert q is not None
    pos, _ = world.kinematics.fk(q)
    assert math.dist(pos, (0.45, 0.3, 0.05)) < 0.006


def _overlaps(rec, lo, hi) -> bool:
    corners = [(x, y) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])]
    corners.append(((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2))
    for x, y in corners:
        c, s = math.cos(rec.yaw), math.sin(rec.yaw)
        dx, dy = x - rec.position[0], y - rec.position[1]
        if abs(c * dx + s * dy) < rec.inner[0] / 2 and abs(-s * dx + c * dy) < rec.inner[1] / 2:
            return True
    return False


def test_snapshot_parks_the_arm_clear_of_every_receptacle(tmp_path):
    with World.from_file(LIVING_ROOM, seed=0) as w:
        home_links = [pb.getAABB(w.robot, link, physicsClientId=w.client) for link in range(12)]
        # At home the hand hangs over the table in front of the base.
        assert any(lo[0] > 0.3 for lo, _ in home_links)
        w.snapshot(str(tmp_path / 'top.png'), 'top')
        for link in range(12):
            lo, hi = pb.getAABB(w.robot, link, physicsClientId=w.client)
            assert hi[0] < 0.3
            for rec in w.spec.receptacles:
                assert not _overlaps(rec, lo, hi), (link, rec.name)
        # The arm comes back from its parking place for the next action.
        assert w.pick_and_place('orange', 'fruit bowl').success


def test_where_reads_the_true_shape_over_the_rim(world):
    """An object whose centre is inside but which hangs over the wall is not 'in' it."""
    body = world.body_id('toy block')
    rec = world.receptacles['bin']
    floor = 0.01
    c, s = math.cos(rec.yaw), math.sin(rec.yaw)
    # Resting on the floor just inside the long wall: in.
    lx, ly = 0.0, rec.inner[1] / 2 - 0.03
    x, y = rec.position[0] + c * lx - s * ly, rec.position[1] + s * lx + c * ly
    pb.resetBasePositionAndOrientation(body, (x, y, floor + 0.026), (0, 0, 0, 1),
                                       physicsClientId=world.client)
    assert world.where('toy block') == 'bin'
    # The same centre, tilted over the wall so that one side sticks out: not in.
    lx, ly = 0.0, rec.inner[1] / 2 - 0.012
    x, y = rec.position[0] + c * lx - s * ly, rec.position[1] + s * lx + c * ly
    tilt = pb.getQuaternionFromEuler((0.0, 0.0, rec.yaw + math.pi / 4))
    pb.resetBasePositionAndOrientation(body, (x, y, floor + 0.09), tilt,
                                       physicsClientId=world.client)
    assert world.where('toy block') is None


def test_banana_lies_flat_and_does_not_roll_over():
    with World.from_names(['banana'], ['tray'], seed=0) as w:
        body = w.body_id('banana')
        pb.resetBaseVelocity(body, (0, 0, 0), (3.0, 0.0, 0.0), physicsClientId=w.client)
        w.motion.run(1.0, 'settle')
        orn = pb.getBasePositionAndOrientation(body, physicsClientId=w.client)[1]
        up = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)[2, 2]
        assert up > 0.97


def test_bench_never_sends_a_receptacle_more_than_it_holds():
    rng = random.Random(3)
    sent = {}
    names = ['tray', 'shelf', 'bin']
    picks = [bench.choose_receptacle(rng, names, sent) for _ in range(6)]
    assert max(picks.count(n) for n in names) <= bench.PER_RECEPTACLE
    again = bench.choose_receptacle(rng, names, sent, exclude=picks[0])
    assert again != picks[0]


def test_living_room_demo_every_object_to_its_category_then_toys_to_the_shelf():
    """The demo's whole tidy-up: toys, fruit, books, a bottle; then the toys move to the shelf."""
    first = {'toy airplane': 'storage box', 'toy car': 'storage box',
             'Lego brick': 'storage box', 'tennis ball': 'storage box', 'apple': 'fruit bowl',
             'banana': 'fruit bowl', 'orange': 'fruit bowl', 'book': 'shelf',
             'magazine': 'shelf', 'water bottle': 'recycling bin'}
    toys = ['toy airplane', 'toy car', 'Lego brick', 'tennis ball']
    with World.from_file(LIVING_ROOM, seed=0) as w:
        assert set(first) == set(w.object_names)
        for name, rec in first.items():
            result = w.pick_and_place(name, rec)
            assert result.success, (name, rec, result)
        for name in toys:
            result = w.pick_and_place(name, 'shelf')
            assert result.success, (name, result)
        final = dict(first, **{t: 'shelf' for t in toys})
        assert w.placements() == final


def test_poses_exported_after_a_placement_restore_a_new_world(world):
    assert world.pick_and_place('toy block', 'tray').success
    poses = world.export_poses()
    assert set(poses) == {'toy block', 'apple'}
    with World(small_scene(), seed=0) as again:
        assert again.where('toy block') is None
        with pytest.raises(ValueError, match='pear'):
            again.import_poses({'pear': poses['apple']})
        with pytest.raises(ValueError, match='toy block'):
            again.import_poses({'toy block': {'position': [0.0, 0.0]}})
        again.import_poses(poses)
        assert again.placements() == world.placements() == {'toy block': 'tray', 'apple': None}
        moved = again.export_poses()
        for name, pose in poses.items():
            assert np.allclose(moved[name]['position'], pose['position'], atol=0.01), name
        assert again.pick_and_place('apple', 'tray').success  # the restored tray still holds
        assert again.placements() == {'toy block': 'tray', 'apple': 'tray'}
