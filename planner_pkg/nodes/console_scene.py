"""The console's 3D scene on viser: the robot, what `scene_markers` shows, the camera image.

The Panda comes from `robot_description` and is posed by `joint_states`; receptacles, objects,
labels and plan arrows come from `scene_markers`; `camera/image` goes to a GUI panel.

The robot is drawn from its URDF with `viser.extras.ViserUrdf` (on yourdfpy). The URDF's mesh
references are absolute `file://` paths on the simulator's host; where they cannot be read (a
console on another host) the links are drawn as a stick figure from the URDF's own kinematics
at the received joint positions, so the arm still moves on the page.
"""

from __future__ import annotations

import io
import logging
import threading
import time
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

LOG = logging.getLogger(__name__)

# visualization_msgs/Marker constants (the message's own, repeated to keep this module light)
ARROW, CUBE, SPHERE, CYLINDER, TEXT_VIEW_FACING = 0, 1, 2, 3, 9
ADD, DELETE, DELETEALL = 0, 2, 3
ROBOT_ROOT = '/robot'
MARKER_ROOT = '/markers'


def _file_path(fname: str) -> str:
    """Return the local path of a URDF mesh reference (`file://` stripped; yourdfpy's hook)."""
    return fname[len('file://'):] if fname.startswith('file://') else fname


class RobotView:
    """The Panda in the viser scene, posed by the latest joint positions."""

    def __init__(self, server: Any) -> None:
        self.server = server
        self.urdf: Any = None
        self.view: Any = None
        self.mode = 'waiting for robot_description'
        self._lock = threading.Lock()
        self._latest: Dict[str, float] = {}
        self._dirty = False
        self._sticks: Any = None
        self.received = 0                     # joint_states messages received
        self._first: Dict[str, float] = {}    # each joint's first position received
        self.travel = 0.0                     # largest distance of a joint from its first

    def load(self, urdf_text: str) -> str:
        """Build the robot from URDF text; return how it is drawn ('meshes' or 'links')."""
        from viser.extras import ViserUrdf
        import yourdfpy

        urdf = yourdfpy.URDF.load(io.StringIO(urdf_text), filename_handler=_file_path,
                                  build_scene_graph=True, load_meshes=True)
        meshes = urdf.scene is not None and len(urdf.scene.geometry) > 0
        if self.view is not None:
            self.view.remove()
        self.urdf = urdf
        self.view = ViserUrdf(self.server, urdf, root_node_name=ROBOT_ROOT,
                              load_meshes=meshes)
        self.mode = 'meshes' if meshes else 'links (meshes not readable on this host)'
        with self._lock:
            self._dirty = True
        self.apply()
        return self.mode

    def set_joints(self, names: Sequence[str], positions: Sequence[float]) -> None:
        """Remember the newest joint positions (applied by `apply`)."""
        with self._lock:
            self.received += 1
            for name, position in zip(names, (float(p) for p in positions)):
                first = self._first.setdefault(name, position)
                self.travel = max(self.travel, abs(position - first))
                self._latest[name] = position
            self._dirty = True

    def joint_positions(self) -> Dict[str, float]:
        """Return the newest joint positions received."""
        with self._lock:
            return dict(self._latest)

    def apply(self) -> bool:
        """Pose the robot at the newest joint positions; return False when nothing changed."""
        with self._lock:
            if not self._dirty or self.view is None:
                return False
            self._dirty = False
            latest = dict(self._latest)
        names = self.view.get_actuated_joint_names()
        cfg = np.array([latest.get(name, 0.0) for name in names])
        self.view.update_cfg(cfg)
        if not self.mode.startswith('meshes'):
            self._draw_sticks()
        return True

    def _draw_sticks(self) -> None:
        """Draw each joint as a segment from its parent link's origin to its child's."""
        urdf = self.urdf
        segments = []
        for joint in urdf.joint_map.values():
            a = urdf.get_transform(joint.parent, urdf.base_link)[:3, 3]
            b = urdf.get_transform(joint.child, urdf.base_link)[:3, 3]
            segments.append((a, b))
        if segments:
            self._sticks = self.server.scene.add_line_segments(
                f'{ROBOT_ROOT}/links', np.array(segments, dtype=np.float32),
                colors=(230, 230, 230), thickness=0.03)


def _rgb(color: Any) -> Tuple[Tuple[int, int, int], Optional[float]]:
    """Return a marker colour as viser's RGB bytes and an opacity (None: opaque)."""
    rgb = tuple(int(round(255 * max(0.0, min(1.0, c)))) for c in (color.r, color.g, color.b))
    alpha = float(color.a) if color.a else 1.0
    return rgb, (None if alpha >= 0.999 else alpha)  # type: ignore[return-value]


def _pose(marker: Any) -> Dict[str, Any]:
    p, q = marker.pose.position, marker.pose.orientation
    wxyz = (q.w, q.x, q.y, q.z) if (q.w, q.x, q.y, q.z) != (0, 0, 0, 0) else (1, 0, 0, 0)
    return {'position': (p.x, p.y, p.z), 'wxyz': wxyz}


class MarkerView:
    """`visualization_msgs/MarkerArray` drawn in viser, one scene node per (ns, id)."""

    def __init__(self, server: Any) -> None:
        self.server = server
        self.handles: Dict[Tuple[str, int], Any] = {}
        self.labels: Dict[str, str] = {}   # scene name -> label text (what the page shows)

    def apply(self, markers: Sequence[Any]) -> int:
        """Apply the markers in order (DELETEALL, DELETE, ADD/MODIFY); return how many drawn."""
        for marker in markers:
            key = (marker.ns, int(marker.id))
            if marker.action == DELETEALL:
                self.clear()
            elif marker.action == DELETE:
                self._remove(key)
            else:
                self._remove(key)
                handle = self._add(marker, f'{MARKER_ROOT}/{marker.ns or "default"}/'
                                           f'{int(marker.id)}')
                if handle is not None:
                    self.handles[key] = handle
        return len(self.handles)

    def counts(self) -> Dict[str, int]:
        """Return how many markers of each namespace are drawn."""
        out: Dict[str, int] = {}
        for ns, _ in self.handles:
            out[ns] = out.get(ns, 0) + 1
        return out

    def clear(self) -> None:
        """Remove every marker drawn."""
        for key in list(self.handles):
            self._remove(key)

    def _remove(self, key: Tuple[str, int]) -> None:
        handle = self.handles.pop(key, None)
        if handle is not None:
            self.labels.pop(handle.name, None)
            handle.remove()

    def _add(self, marker: Any, name: str) -> Any:
        scene = self.server.scene
        rgb, opacity = _rgb(marker.color)
        s = marker.scale
        if marker.type == CUBE:
            return scene.add_box(name, color=rgb, dimensions=(s.x, s.y, s.z), opacity=opacity,
                                 **_pose(marker))
        if marker.type == SPHERE:
            return scene.add_icosphere(name, radius=0.5, scale=(s.x, s.y, s.z), color=rgb,
                                       opacity=opacity, **_pose(marker))
        if marker.type == CYLINDER:
            return scene.add_cylinder(name, radius=0.5, height=1.0, scale=(s.x, s.y, s.z),
                                      color=rgb, opacity=opacity, **_pose(marker))
        if marker.type == TEXT_VIEW_FACING:
            self.labels[name] = marker.text
            return scene.add_label(name, marker.text, **_pose(marker))
        if marker.type == ARROW and len(marker.points) >= 2:
            a, b = marker.points[0], marker.points[1]
            points = np.array([[[a.x, a.y, a.z], [b.x, b.y, b.z]]], dtype=np.float32)
            return scene.add_arrows(name, points, colors=rgb, shaft_radius=max(s.x, 0.005) / 2,
                                    head_radius=max(s.y, 0.01) / 2,
                                    head_length=max(s.z, 0.02), **_pose(marker))
        LOG.debug('marker type %s of %s not drawn', marker.type, name)
        return None


def label_texts(view: MarkerView) -> List[str]:
    """Return the texts of the labels on the scene, sorted."""
    return sorted(view.labels.values())


# sensor_msgs/Image encodings the camera panel draws: channels, and how to reach RGB.
ENCODINGS = {'rgb8': 3, 'bgr8': 3, 'rgba8': 4, 'bgra8': 4, 'mono8': 1}
CAMERA_SILENT = 5.0   # seconds without an image after which the panel hides it


def image_array(width: int, height: int, encoding: str, step: int, data: Any) -> np.ndarray:
    """Return an Image message's pixels as an RGB array (height, width, 3) of uint8.

    Rows may be padded (`step` bytes each). Raise ValueError for an encoding not in ENCODINGS
    or a size the data does not fill.
    """
    channels = ENCODINGS.get(encoding)
    if channels is None:
        raise ValueError(f'encoding {encoding!r}: the console draws {", ".join(ENCODINGS)}')
    size, row = len(data), width * channels
    if width <= 0 or height <= 0:
        raise ValueError(f'{width}x{height}: an image needs a positive width and height')
    if step < row:
        raise ValueError(f'step {step} is shorter than a row of {width} {encoding} pixels '
                         f'({row} bytes)')
    if size < step * height:
        raise ValueError(f'{width}x{height} {encoding} with step {step} needs '
                         f'{step * height} bytes, got {size}')
    rows = np.frombuffer(data, dtype=np.uint8, count=step * height).reshape(height, step)
    pixels = rows[:, :width * channels].reshape(height, width, channels)
    if channels == 1:
        return np.repeat(pixels, 3, axis=2)
    rgb = pixels[..., 2::-1] if encoding.startswith('bgr') else pixels[..., :3]
    return np.ascontiguousarray(rgb)


class CameraPanel:
    """The newest camera image in a GUI panel, drawn at most `rate` times a second.

    `offer` (any thread) keeps the newest image; `update` (the page's timer) draws it when the
    last drawing is at least 1 / rate s old, and hides the image after CAMERA_SILENT s without
    one, so a camera that stops (or is off: `camera_rate` 0 at the world's owner) shows a note
    instead of a stale picture.
    """

    def __init__(self, gui: Any, rate: float = 2.0,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.rate, self.clock = rate, clock
        self.note = gui.add_markdown('*No camera image yet (camera/image).*')
        self.image = gui.add_image(np.zeros((2, 2, 3), dtype=np.uint8), visible=False)
        self.received = self.drawn = 0
        self._lock = threading.Lock()
        self._pending: Optional[Tuple[int, int, str, int, Any]] = None
        self._arrived = self._drawn_at = -1e9

    def offer(self, width: int, height: int, encoding: str, step: int, data: Any) -> None:
        """Keep an image to draw (the newest wins)."""
        with self._lock:
            self._pending = (int(width), int(height), encoding, int(step), data)
            self._arrived = self.clock()
            self.received += 1

    def update(self) -> bool:
        """Draw the newest image if it is time; return True when one was drawn."""
        now = self.clock()
        with self._lock:
            due = self._pending is not None and now - self._drawn_at >= 1.0 / self.rate
            pending, self._pending = (self._pending, None) if due else (None, self._pending)
            silent = now - self._arrived > CAMERA_SILENT
        if pending is None:
            if silent and self.image.visible:
                self.image.visible = False
                self._say(f'*No camera image for {CAMERA_SILENT:g} s (camera/image).*')
            return False
        self._drawn_at = now
        width, height, encoding = pending[:3]
        try:
            self.image.image = image_array(*pending)
        except ValueError as exc:
            self._say(f'camera/image not drawn: {exc}')
            return False
        self.image.visible = True
        self._say(f'camera/image {width}x{height} {encoding}, drawn at most {self.rate:g} Hz')
        self.drawn += 1
        return True

    def _say(self, text: str) -> None:
        if self.note.content != text:
            self.note.content = text
