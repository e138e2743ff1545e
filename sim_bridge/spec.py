"""Scene description for the simulated tidying table: objects, receptacles and their layout.

A `SceneSpec` is plain data.  It comes from a scene file (`load_scene`) or from bare names
(`scene_from_names`, for TidyBot scenarios), and `sim_bridge.world.World` turns it into bodies.
All positions are metres in the robot frame: the Panda's base sits at the origin of the table
top, facing +x; z is measured from the table top.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
import math
import random
from typing import Any, Dict, List, Optional, Sequence, Tuple

import yaml

SHAPES = ('box', 'cylinder', 'sphere', 'compound')
TEMPLATES = ('airplane', 'banana', 'car')
RECEPTACLE_KINDS = ('tray', 'box', 'bin', 'shelf')

# Reachable annulus for top-down grasps on the table (metres from the base, radians).
REACH_MIN = 0.39
REACH_MAX = 0.70
ANGLE_MAX = math.radians(150.0)

Colour = Tuple[float, float, float, float]

# Colours far apart in hue so that a snapshot shows which object is which.
PALETTE: Tuple[Colour, ...] = (
    (0.90, 0.10, 0.10, 1.0), (0.10, 0.45, 0.90, 1.0), (0.95, 0.80, 0.10, 1.0),
    (0.20, 0.75, 0.25, 1.0), (0.60, 0.20, 0.80, 1.0), (0.95, 0.50, 0.05, 1.0),
    (0.05, 0.75, 0.75, 1.0), (0.90, 0.30, 0.60, 1.0), (0.55, 0.35, 0.15, 1.0),
    (0.45, 0.45, 0.45, 1.0), (0.60, 0.85, 0.10, 1.0), (0.15, 0.15, 0.55, 1.0),
    (1.00, 0.60, 0.60, 1.0), (0.00, 0.50, 0.30, 1.0), (0.75, 0.75, 0.30, 1.0),
    (0.35, 0.65, 1.00, 1.0), (0.70, 0.05, 0.30, 1.0), (0.95, 0.95, 0.95, 1.0),
    (0.30, 0.30, 0.10, 1.0), (0.50, 0.90, 0.70, 1.0),
)
RECEPTACLE_COLOURS: Tuple[Colour, ...] = (
    (0.55, 0.40, 0.25, 1.0), (0.30, 0.35, 0.45, 1.0), (0.40, 0.55, 0.40, 1.0),
    (0.65, 0.55, 0.45, 1.0), (0.45, 0.30, 0.45, 1.0), (0.35, 0.50, 0.60, 1.0),
)


class SceneError(ValueError):
    """A scene file or spec is malformed; the message names the entry and field."""


@dataclass
class ObjectSpec:
    """One graspable object.

    `size` depends on `shape`: box (x, y, z) full extents; cylinder (radius, height); sphere
    (radius,); compound (scale,) applied to the template's nominal size.  `position` is the
    (x, y) of the object's centre on the table, `yaw` its heading in radians.
    """

    name: str
    shape: str
    size: Tuple[float, ...]
    colour: Colour = (0.8, 0.2, 0.2, 1.0)
    mass: float = 0.1
    position: Tuple[float, float] = (0.5, 0.0)
    yaw: float = 0.0
    template: str = ''
    friction: float = 1.0

    @property
    def shape_class(self) -> str:
        """Return the benchmark class: the primitive, or the template of a compound."""
        return self.template if self.shape == 'compound' else self.shape


@dataclass
class ReceptacleSpec:
    """One receptacle: a floor with walls (tray, box, bin) or a raised board with a lip (shelf).

    `inner` is the (x, y) inner size in the receptacle frame, `wall` the wall height above the
    floor, `floor` the floor height above the table.  `capacity` caps how many objects it takes
    (0: as many as fit).
    """

    name: str
    kind: str = 'tray'
    colour: Colour = (0.55, 0.40, 0.25, 1.0)
    position: Tuple[float, float] = (0.5, 0.3)
    yaw: float = 0.0
    inner: Tuple[float, float] = (0.28, 0.22)
    wall: float = 0.03
    floor: float = 0.0
    capacity: int = 0


@dataclass
class SceneSpec:
    """A whole table: objects and receptacles, plus the table's extent around the robot."""

    objects: List[ObjectSpec] = field(default_factory=list)
    receptacles: List[ReceptacleSpec] = field(default_factory=list)
    name: str = 'scene'

    def validate(self) -> None:
        """Raise `SceneError` for duplicate names or unknown shapes and kinds."""
        seen = set()
        for obj in self.objects:
            if obj.name in seen:
                raise SceneError(f'duplicate object name {obj.name!r}')
            seen.add(obj.name)
            if obj.shape not in SHAPES:
                raise SceneError(f'object {obj.name!r}: unknown shape {obj.shape!r}')
            if obj.shape == 'compound' and obj.template not in TEMPLATES:
                raise SceneError(f'object {obj.name!r}: unknown template {obj.template!r}')
            need = {'box': 3, 'cylinder': 2, 'sphere': 1, 'compound': 1}[obj.shape]
            if len(obj.size) != need:
                raise SceneError(f'object {obj.name!r}: size needs {need} numbers')
            if obj.mass <= 0:
                raise SceneError(f'object {obj.name!r}: mass must be positive')
        names = set()
        for rec in self.receptacles:
            if rec.name in names:
                raise SceneError(f'duplicate receptacle name {rec.name!r}')
            names.add(rec.name)
            if rec.kind not in RECEPTACLE_KINDS:
                raise SceneError(f'receptacle {rec.name!r}: unknown kind {rec.kind!r}')

    def to_dict(self) -> Dict[str, Any]:
        """Return the spec as plain data (the scene file format)."""
        return {'name': self.name,
                'objects': [_plain(asdict(o)) for o in self.objects],
                'receptacles': [_plain(asdict(r)) for r in self.receptacles]}


def _plain(d: Dict[str, Any]) -> Dict[str, Any]:
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in d.items()}


def _tuple(entry: Dict[str, Any], key: str, where: str, default: Any) -> Any:
    value = entry.get(key, default)
    if isinstance(value, (int, float)):
        return (float(value),)
    try:
        return tuple(float(v) for v in value)
    except (TypeError, ValueError):
        raise SceneError(f'{where}: field {key!r} must be a list of numbers') from None


def _object_from(entry: Dict[str, Any], index: int, path: str) -> ObjectSpec:
    where = f'{path}: objects[{index}]'
    if not isinstance(entry, dict) or 'name' not in entry:
        raise SceneError(f'{where}: needs at least a name')
    name = str(entry['name'])
    guess = guess_object(name, index)
    colour = _tuple(entry, 'colour', where, guess.colour)
    return ObjectSpec(
        name=name,
        shape=str(entry.get('shape', guess.shape)),
        size=_tuple(entry, 'size', where, guess.size),
        colour=colour if len(colour) == 4 else colour + (1.0,),
        mass=float(entry.get('mass', guess.mass)),
        position=_tuple(entry, 'position', where, guess.position)[:2],
        yaw=float(entry.get('yaw', 0.0)),
        template=str(entry.get('template', guess.template if 'shape' not in entry else '')),
        friction=float(entry.get('friction', 1.0)),
    )


def _receptacle_from(entry: Dict[str, Any], index: int, path: str) -> ReceptacleSpec:
    where = f'{path}: receptacles[{index}]'
    if not isinstance(entry, dict) or 'name' not in entry:
        raise SceneError(f'{where}: needs at least a name')
    guess = guess_receptacle(str(entry['name']), index)
    colour = _tuple(entry, 'colour', where, guess.colour)
    return ReceptacleSpec(
        name=str(entry['name']),
        kind=str(entry.get('kind', guess.kind)),
        colour=colour if len(colour) == 4 else colour + (1.0,),
        position=_tuple(entry, 'position', where, guess.position)[:2],
        yaw=float(entry.get('yaw', guess.yaw)),
        inner=_tuple(entry, 'inner', where, guess.inner)[:2],
        wall=float(entry.get('wall', guess.wall)),
        floor=float(entry.get('floor', guess.floor)),
        capacity=int(entry.get('capacity', 0)),
    )


def load_scene(path: str) -> SceneSpec:
    """Read a scene YAML file (`name`, `objects`, `receptacles`) into a validated spec."""
    with open(path, encoding='utf-8') as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict):
        raise SceneError(f'{path}: expected a mapping with objects and receptacles')
    objects = data.get('objects') or []
    receptacles = data.get('receptacles') or []
    if not isinstance(objects, list) or not isinstance(receptacles, list):
        raise SceneError(f'{path}: objects and receptacles must be lists')
    spec = SceneSpec(
        objects=[_object_from(e, i, path) for i, e in enumerate(objects)],
        receptacles=[_receptacle_from(e, i, path) for i, e in enumerate(receptacles)],
        name=str(data.get('name', 'scene')),
    )
    spec.validate()
    # A file that gives no positions at all is laid out like a scene built from names.
    if not any('position' in e for e in objects + receptacles):
        layout(spec, int(data.get('layout_seed', 0)))
    return spec


# --- Guessing a shape from a name -------------------------------------------------------------

# Keyword -> (shape, size, mass, template).  Sizes stay inside the Panda gripper's 8 cm opening.
_SPHERES = ('ball', 'apple', 'orange', 'peach', 'plum', 'lemon', 'lime', 'tomato', 'onion',
            'potato', 'egg', 'grape', 'pear', 'kiwi', 'marble', 'globe', 'yarn', 'sock')
_CYLINDERS = ('bottle', 'can', 'cup', 'mug', 'jar', 'marker', 'pen', 'pencil', 'crayon',
              'candle', 'glass', 'tube', 'roll', 'soda', 'shaker', 'flashlight', 'battery',
              'spray', 'lotion', 'shampoo', 'vase', 'tumbler', 'thermos', 'lipstick', 'carrot',
              'cucumber', 'corn', 'baton', 'stick', 'straw', 'chopstick', 'spoon', 'fork')
_FLAT = ('book', 'magazine', 'notebook', 'dvd', 'cd', 'phone', 'remote', 'wallet', 'tablet',
         'card', 'envelope', 'letter', 'folder', 'album', 'comic', 'puzzle', 'game', 'coaster',
         'mouse', 'napkin', 'towel', 'shirt', 'pants', 'dress', 'sweater', 'khakis', 'jeans')
_TEMPLATE_WORDS = {'airplane': ('airplane', 'aeroplane', 'plane', 'jet', 'helicopter', 'rocket'),
                   'banana': ('banana', 'boomerang', 'hot dog', 'sausage'),
                   'car': ('car', 'truck', 'train', 'bus', 'tractor', 'vehicle')}


def _has_word(name: str, words: Sequence[str]) -> bool:
    tokens = name.lower().replace('-', ' ').replace("'", ' ').split()
    text = ' '.join(tokens)
    for w in words:
        if ' ' in w:
            if w in text:
                return True
        elif w in tokens or (w + 's') in tokens or (w + 'es') in tokens:
            return True
    return False


def guess_object(name: str, index: int = 0) -> ObjectSpec:
    """Return a plausible primitive for an object name (position left at the default)."""
    colour = PALETTE[index % len(PALETTE)]
    for template, words in _TEMPLATE_WORDS.items():
        if _has_word(name, words):
            return ObjectSpec(name, 'compound', (1.0,), colour, 0.08, template=template)
    if _has_word(name, _SPHERES):
        return ObjectSpec(name, 'sphere', (0.030,), colour, 0.12)
    if _has_word(name, _CYLINDERS):
        return ObjectSpec(name, 'cylinder', (0.024, 0.10), colour, 0.12)
    if _has_word(name, _FLAT):
        return ObjectSpec(name, 'box', (0.13, 0.055, 0.025), colour, 0.15)
    return ObjectSpec(name, 'box', (0.05, 0.045, 0.05), colour, 0.10)


def guess_receptacle(name: str, index: int = 0) -> ReceptacleSpec:
    """Return a receptacle kind and size for a receptacle name (position left at default)."""
    colour = RECEPTACLE_COLOURS[index % len(RECEPTACLE_COLOURS)]
    if _has_word(name, ('shelf', 'rack', 'shelves', 'cabinet', 'cupboard', 'counter',
                        'nightstand', 'dresser', 'desk')):
        return ReceptacleSpec(name, 'shelf', colour, inner=(0.44, 0.26), wall=0.015, floor=0.10)
    if _has_word(name, ('bin', 'trash', 'basket', 'hamper', 'bucket', 'can', 'sink',
                        'backpack')):
        return ReceptacleSpec(name, 'bin', colour, inner=(0.42, 0.30), wall=0.08)
    if _has_word(name, ('box', 'chest', 'container', 'drawer', 'closet', 'storage',
                        'fridge', 'oven')):
        return ReceptacleSpec(name, 'box', colour, inner=(0.42, 0.30), wall=0.06)
    return ReceptacleSpec(name, 'tray', colour, inner=(0.42, 0.30), wall=0.025)


# --- Layout -----------------------------------------------------------------------------------

def polar(radius: float, angle: float) -> Tuple[float, float]:
    """Return the (x, y) of a point at `radius` and `angle` around the robot base."""
    return radius * math.cos(angle), radius * math.sin(angle)


def _receptacle_reach(rec: ReceptacleSpec) -> float:
    return 0.5 * math.hypot(*rec.inner) + 0.03


def layout(spec: SceneSpec, seed: int = 0) -> SceneSpec:
    """Place the receptacles on an outer arc and the objects on free reachable spots, in place.

    Receptacles are spread evenly over the reachable angles with their long side along the arc;
    the objects fill the rest of the reachable annulus, far enough apart for the palm.  The seed
    shuffles which spot each object gets, so that trials differ but each seed is repeatable.
    """
    rng = random.Random(seed)
    n_rec = len(spec.receptacles)
    if n_rec:
        step = 2 * ANGLE_MAX / n_rec
        for i, rec in enumerate(spec.receptacles):
            angle = -ANGLE_MAX + step * (i + 0.5)
            radial, along = sorted(rec.inner)
            rec.inner = (radial, along)
            rec.position = polar(REACH_MAX - 0.08 - radial / 2 + 0.13, angle)
            rec.yaw = angle
    spots: List[Tuple[float, float]] = []
    for pitch in (0.15, 0.135, 0.12):
        spots = _free_spots(spec.receptacles, pitch)
        if len(spots) >= len(spec.objects):
            break
    if len(spots) < len(spec.objects):
        raise SceneError(f'{len(spec.objects)} objects do not fit beside '
                         f'{n_rec} receptacles ({len(spots)} free spots)')
    rng.shuffle(spots)
    # Prefer spots in front of the robot: sort the shuffled spots by angle in coarse bands.
    spots.sort(key=lambda s: round(abs(math.atan2(s[1], s[0])) / 0.5))
    for obj, (x, y) in zip(spec.objects, spots):
        obj.position = (x, y)
        obj.yaw = rng.uniform(-0.4, 0.4) + math.atan2(y, x)
    return spec


def _free_spots(receptacles: Sequence[ReceptacleSpec],
                pitch: float) -> List[Tuple[float, float]]:
    spots = []
    r = REACH_MIN + 0.01
    while r <= REACH_MAX - 0.02:
        n = max(1, int(2 * ANGLE_MAX * r / pitch))
        for k in range(n):
            angle = -ANGLE_MAX + (k + 0.5) * 2 * ANGLE_MAX / n
            x, y = polar(r, angle)
            if all(_clear_of(rec, x, y, _margin(rec)) for rec in receptacles):
                spots.append((x, y))
        r += pitch * 0.9
    return spots


def _margin(rec: ReceptacleSpec) -> float:
    """Return how far an object stays from a receptacle's walls on the table.

    Beside a wall taller than a lying object, the palm (about 11 cm either side of the grasp
    point along the closing direction) would land on the wall, so keep a palm's length away.
    """
    return 0.105 if rec.floor + rec.wall > 0.04 else 0.07


def _clear_of(rec: ReceptacleSpec, x: float, y: float, margin: float) -> bool:
    c, s = math.cos(rec.yaw), math.sin(rec.yaw)
    dx, dy = x - rec.position[0], y - rec.position[1]
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return abs(lx) > rec.inner[0] / 2 + 0.02 + margin or abs(ly) > rec.inner[1] / 2 + 0.02 + margin


def scene_from_names(objects: Sequence[str], receptacles: Sequence[str], seed: int = 0,
                     name: str = 'from_names') -> SceneSpec:
    """Build a laid-out scene of labelled primitives from bare object and receptacle names."""
    spec = SceneSpec(objects=[guess_object(n, i) for i, n in enumerate(objects)],
                     receptacles=[guess_receptacle(n, i) for i, n in enumerate(receptacles)],
                     name=name)
    spec.validate()
    return layout(spec, seed)


def receptacle_local(rec: ReceptacleSpec, x: float, y: float) -> Tuple[float, float]:
    """Return the point (x, y) in the receptacle's frame."""
    c, s = math.cos(rec.yaw), math.sin(rec.yaw)
    dx, dy = x - rec.position[0], y - rec.position[1]
    return c * dx + s * dy, -s * dx + c * dy


def receptacle_world(rec: ReceptacleSpec, lx: float, ly: float) -> Tuple[float, float]:
    """Return the receptacle-frame point (lx, ly) in the robot frame."""
    c, s = math.cos(rec.yaw), math.sin(rec.yaw)
    return rec.position[0] + c * lx - s * ly, rec.position[1] + s * lx + c * ly


def find_spec(items: Sequence[Any], name: str) -> Optional[Any]:
    """Return the item whose `name` matches, or None."""
    for item in items:
        if item.name == name:
            return item
    return None
