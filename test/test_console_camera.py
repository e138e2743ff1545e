"""The console's camera panel: pixels, throttling, silence, and a message reaching the panel.

Image pixels become RGB (padding, bgr8, rgba8, mono8; anything else a clear error), the panel
draws at most camera_rate Hz (the newest image wins) and hides the image when none comes, and
a camera/image message published on the graph reaches the panel of a running console node.
"""

import time

import numpy as np
import pytest
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Image

from planner_pkg.nodes.common import TOPIC_IMAGE
from planner_pkg.nodes.console_scene import CAMERA_SILENT, CameraPanel, image_array


def pixels(width: int, height: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (height, width, 3), dtype=np.uint8)


def test_rgb8_rows_with_padding_bgr8_and_mono8_become_rgb():
    rgb = pixels(3, 2)
    padded = np.zeros((2, 3 * 3 + 2), dtype=np.uint8)
    padded[:, :9] = rgb.reshape(2, 9)
    assert np.array_equal(image_array(3, 2, 'rgb8', 11, padded.tobytes()), rgb)
    bgr = rgb[..., ::-1].tobytes()
    assert np.array_equal(image_array(3, 2, 'bgr8', 9, bgr), rgb)
    rgba = np.concatenate([rgb, np.full((2, 3, 1), 7, np.uint8)], axis=2)
    assert np.array_equal(image_array(3, 2, 'rgba8', 12, rgba.tobytes()), rgb)
    mono = image_array(2, 1, 'mono8', 2, bytes([5, 200]))
    assert mono.shape == (1, 2, 3) and mono[0, 1].tolist() == [200, 200, 200]


@pytest.mark.parametrize('args, words', [
    ((2, 2, '16UC1', 4, bytes(8)), "encoding '16UC1'"),
    ((4, 2, 'rgb8', 12, bytes(20)), 'needs 24 bytes, got 20'),
    ((4, 2, 'rgb8', 6, bytes(24)), 'step 6 is shorter than a row of 4 rgb8 pixels'),
    ((0, 2, 'rgb8', 0, b''), '0x2'),
])
def test_an_image_it_cannot_draw_is_a_clear_error(args, words):
    with pytest.raises(ValueError, match=words):
        image_array(*args)


class Clock:
    def __init__(self) -> None:
        self.t = 0.0

    def __call__(self) -> float:
        return self.t


def test_the_panel_draws_the_newest_at_most_rate_hz_and_hides_when_silent(viser_server):
    clock = Clock()
    panel = CameraPanel(viser_server.gui, rate=2.0, clock=clock)
    assert not panel.image.visible and not panel.update()
    first, second, third = pixels(4, 2, 1), pixels(4, 2, 2), pixels(4, 2, 3)
    panel.offer(4, 2, 'rgb8', 12, first.tobytes())
    assert panel.update() and panel.image.visible
    assert np.array_equal(panel.image.image, first)
    clock.t = 0.2
    panel.offer(4, 2, 'rgb8', 12, second.tobytes())
    panel.offer(4, 2, 'rgb8', 12, third.tobytes())
    assert not panel.update()                      # 0.2 s after the last drawing: too soon
    clock.t = 0.5
    assert panel.update() and np.array_equal(panel.image.image, third)   # the newest wins
    assert (panel.received, panel.drawn) == (3, 2)
    assert 'camera/image 4x2 rgb8, drawn at most 2 Hz' in panel.note.content
    clock.t = 0.2 + CAMERA_SILENT + 0.1
    assert not panel.update() and not panel.image.visible
    assert 'No camera image' in panel.note.content
    clock.t += 1.0
    panel.offer(4, 2, 'yuv422', 8, bytes(8))
    assert not panel.update() and not panel.image.visible
    assert "encoding 'yuv422'" in panel.note.content   # the reason, and the console stays up


def test_a_camera_image_message_reaches_the_console_panel(context, viser_server):
    from planner_pkg.nodes.console import ConsoleNode

    console = ConsoleNode(server=viser_server, context=context)
    camera = Node('camera_probe', context=context)
    executor = SingleThreadedExecutor(context=context)
    try:
        executor.add_node(console)
        executor.add_node(camera)
        publisher = camera.create_publisher(Image, TOPIC_IMAGE, qos_profile_sensor_data)
        want = pixels(8, 4, 5)
        msg = Image(width=8, height=4, encoding='rgb8', step=24, data=want.tobytes())
        deadline = time.monotonic() + 30.0
        while console.panels.camera.drawn == 0:
            assert time.monotonic() < deadline, 'no image reached the camera panel in 30 s'
            if publisher.get_subscription_count():
                publisher.publish(msg)   # best effort: repeat until one is drawn
            executor.spin_once(timeout_sec=0.1)
        assert console.panels.camera.image.visible
        assert np.array_equal(console.panels.camera.image.image, want)
    finally:
        executor.shutdown()
        camera.destroy_node()
        console.destroy_node()
