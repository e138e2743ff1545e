"""The web console in a real browser: Debian's chromium driven by Playwright for Python.

The real graph runs as processes: the executor on the PyBullet world (`sim:=pybullet`, its
internal arm), which publishes the world-state topics the console draws (joint_states,
robot_description, scene_markers), the replanner and summarizer on the scripted backend, the
gate, and the console. The test opens the page, waits for the 3D scene (a WebGL canvas), the
plan, the scene panel naming every receptacle and object drawn from the markers and the camera
panel showing the simulator's image, sends a conflicting request with the Send button and reads
the verdict `new`, the new plan revision and its diff off the page, sees the arm put the toys
on the shelf (/scene) and the scene panel report joints that moved, then a rephrasing
(`rephrase`, no new revision) and an empty request (rejected, `empty`). It saves a screenshot
and prints its path (set PLANNER_CONSOLE_SCREENSHOT to choose it, e.g. docs/console.png).

Needs `apt-get install chromium` (scripts/setup.sh does it where it can) and the `playwright`
package (requirements.txt); without chromium the module is skipped with one message.
"""

from __future__ import annotations

import os
import re
import shutil
import socket

import pytest
from test_graph_loop import (
    OBJECTS,
    RECEPTACLES,
    REQUEST_SHELF,
    TOYS,
    Graph,
    latest_scene,
    scripted_file,
)

CHROMIUM = shutil.which('chromium') or shutil.which('chromium-browser')
if CHROMIUM is None:
    pytest.skip('the browser test needs Chromium: apt-get install chromium (Debian package '
                '`chromium`; scripts/setup.sh installs it when run as root)',
                allow_module_level=True)
sync_api = pytest.importorskip('playwright.sync_api', reason='pip install playwright '
                               '(requirements.txt)')
pytestmark = pytest.mark.ros

CHROMIUM_ARGS = ['--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--no-sandbox']
WEBGL_CANVAS = """() => {
    for (const c of document.querySelectorAll('canvas')) {
        if (c.width > 0 && (c.getContext('webgl2') || c.getContext('webgl'))) return true;
    }
    return false;
}"""
WAIT_MS = 90_000
# The scene panel's line on the joints: how many joint_states came, how far the joints moved.
JOINTS_LINE = re.compile(r'joint_states: (\d+) received, the joints moved up to (\d+\.\d+)')
MOVED = 0.1   # rad: more than the arm's settling at rest, less than any pick


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(('127.0.0.1', 0))
        return sock.getsockname()[1]


def console_log(graph: Graph) -> str:
    with open(os.path.join(graph.folder, 'console.log'), encoding='utf-8') as stream:
        return stream.read()


def send(page, text: str) -> None:
    box = page.locator('textarea').first
    box.fill(text)
    page.get_by_role('button', name='Send').click()


def answer_of(page, ticket: int):
    """Return the locator of the answer panel once it shows request `ticket`."""
    body = page.locator('body')
    sync_api.expect(body).to_contain_text(f'Request #{ticket}', timeout=WAIT_MS)
    return body


def test_console_in_a_browser(tmp_path):
    graph = Graph(str(tmp_path))
    port = free_port()
    browser = None
    try:
        graph.start_graph(scripted_file(graph.folder), sim='pybullet')
        graph.start('console', port=str(port))
        graph.wait_up('console', 'semantic_gate', timeout=90)
        graph.spin_until(lambda: graph.probe.log['plan'], 90, 'the first plan')
        with sync_api.sync_playwright() as play:
            browser = play.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={'width': 1400, 'height': 1200})
            page.goto(f'http://127.0.0.1:{port}/', timeout=WAIT_MS)
            page.wait_for_function(WEBGL_CANVAS, timeout=WAIT_MS)
            body = page.locator('body')
            sync_api.expect(body).to_contain_text('Plan revision 1', timeout=WAIT_MS)
            sync_api.expect(body).to_contain_text('toy car →', timeout=WAIT_MS)
            sync_api.expect(body).to_contain_text('Original summary', timeout=WAIT_MS)
            # The 3D scene drew the simulator's markers: every receptacle and object, labelled.
            sync_api.expect(body).to_contain_text(
                f'Markers drawn: {len(RECEPTACLES)} receptacles, {len(OBJECTS)} objects',
                timeout=WAIT_MS)
            sync_api.expect(body).to_contain_text(
                'Labels: ' + ', '.join(sorted(OBJECTS + RECEPTACLES)), timeout=WAIT_MS)
            # The simulator's camera in its panel (the executor's default 320x240 rgb8).
            sync_api.expect(body).to_contain_text('camera/image 320x240 rgb8, drawn at most',
                                                  timeout=WAIT_MS)

            # A conflicting request: verdict new, a new plan revision and its diff.
            send(page, REQUEST_SHELF)
            body = answer_of(page, 1)
            sync_api.expect(body).to_contain_text('Verdict: new', timeout=WAIT_MS)
            sync_api.expect(body).to_contain_text('New plan revision 2 against revision 1',
                                                  timeout=WAIT_MS)
            sync_api.expect(body).to_contain_text('toy car: storage box -> shelf',
                                                  timeout=WAIT_MS)
            # What the gate understood, as the rules in force on /preference.
            sync_api.expect(body).to_contain_text('toys -> shelf (from revision 1)',
                                                  timeout=WAIT_MS)
            graph.spin_until(lambda: graph.probe.log['scene'] and all(
                latest_scene(graph.probe).get(toy) == 'shelf' for toy in TOYS), 90,
                'the arm to put the toys on the shelf')
            assert [p.revision for p in graph.probe.log['plan']][-1] == 2
            # The robot's joints moved on the page: the console got joint_states that changed.
            sync_api.expect(body).to_contain_text(JOINTS_LINE, timeout=WAIT_MS)
            received, travel = JOINTS_LINE.search(body.inner_text()).groups()
            assert int(received) > 10 and float(travel) > MOVED, (received, travel)

            # The same wish again, reworded: rephrase, no new revision.
            send(page, 'The toys go on the shelf.')
            body = answer_of(page, 2)
            sync_api.expect(body).to_contain_text('Verdict: rephrase', timeout=WAIT_MS)
            sync_api.expect(body).to_contain_text('No new plan revision (still revision 2)',
                                                  timeout=WAIT_MS)

            # An empty request: the gate's reason, and the console is still up.
            send(page, '')
            body = answer_of(page, 3)
            sync_api.expect(body).to_contain_text('Verdict: rejected (empty)', timeout=WAIT_MS)
            sync_api.expect(body).to_contain_text('Nothing changed; your text is still in '
                                                  'the box', timeout=WAIT_MS)
            for close in page.locator('.mantine-Notification-closeButton').all():
                close.click()   # viser's notice of software WebGL would hide the scene
            shot = os.environ.get('PLANNER_CONSOLE_SCREENSHOT') or str(tmp_path / 'console.png')
            page.screenshot(path=shot)
            print(f'console screenshot: {os.path.abspath(shot)}')
        assert [p.revision for p in graph.probe.log['plan']][-1] == 2, 'rephrase replanned'
        log = console_log(graph)
        assert 'robot drawn from robot_description (meshes)' in log, log
    finally:
        graph.stop_cleanly()
