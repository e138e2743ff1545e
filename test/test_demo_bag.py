"""planner-demo records its run: `<run folder>/bag` is a rosbag2 that rosbags reads in full.

The demo runs end to end (no snapshots, its own domain); its bag must hold /plan, /action_done,
/scene and /gate_decision, and exactly the plans, steps and gate decisions the demo's own
timeline saw, decoded from the definitions embedded in the bag.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
import subprocess
import sys

import pytest
from rosbags.highlevel import AnyReader
import rosenv

# It runs the demo (ROS 2 node processes); rosbags, its reader, is a ROS-leg dependency.
pytestmark = pytest.mark.ros


def test_the_demo_run_folder_has_a_readable_bag(tmp_path):
    folder = tmp_path / 'run'
    run = subprocess.run([sys.executable, '-m', 'planner_pkg.tools.demo', '--no-snapshots',
                          '--out', str(folder)],
                         env=rosenv.child_env(int(os.environ['ROS_DOMAIN_ID'])),
                         capture_output=True, text=True, timeout=800)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    assert f'bag: {folder / "bag"}' in run.stdout
    with open(folder / 'timeline.json', encoding='utf-8') as handle:
        events = json.load(handle)

    with AnyReader([Path(folder / 'bag')]) as reader:
        types = {c.topic: c.msgtype for c in reader.connections}
        decoded = {}
        for connection, _, raw in reader.messages():
            decoded.setdefault(connection.topic, []).append(
                reader.deserialize(raw, connection.msgtype))
    assert {'/plan', '/action_done', '/scene', '/gate_decision'} <= set(types), types
    assert types['/action_done'] == 'planner_msgs/msg/ActionDone'
    steps = [(e['plan_revision'], e['step_index'], e['object']) for e in events
             if e['kind'] == 'step']
    assert [(m.plan_revision, m.step_index, m.object_name)
            for m in decoded['/action_done']] == steps
    assert [m.decision for m in decoded['/gate_decision']] == [
        e['decision'] for e in events if e['kind'] == 'gate']
    assert [m.revision for m in decoded['/plan']] == [
        e['revision'] for e in events if e['kind'] == 'plan']
    assert decoded['/scene'][-1].objects
