"""config/foxglove_layout.json: a whole layout whose panels show topics the graph publishes."""

from __future__ import annotations

import json
import os
from typing import Iterator

from rosenv import REPO

from planner_pkg.nodes import common

LAYOUT = os.path.join(REPO, 'config', 'foxglove_layout.json')
# The world-state topics of the visualisation contract (sim_arm / the executor publish them)
WORLD_TOPICS = {'/joint_states', '/robot_description', '/tf', '/tf_static', '/scene_markers',
                '/camera/image', '/camera/camera_info'}
GRAPH_TOPICS = {'/' + getattr(common, name) for name in dir(common) if name.startswith('TOPIC_')}


def leaves(tree) -> Iterator[str]:
    if isinstance(tree, str):
        yield tree
    else:
        yield from leaves(tree['first'])
        yield from leaves(tree['second'])


def test_every_panel_is_laid_out_and_configured():
    with open(LAYOUT, encoding='utf-8') as handle:
        layout = json.load(handle)
    panels = list(leaves(layout['layout']))
    assert sorted(panels) == sorted(layout['configById'])
    kinds = {p.split('!')[0] for p in panels}
    assert {'3D', 'RawMessages', 'Image'} <= kinds


def test_the_panels_show_topics_the_graph_publishes():
    with open(LAYOUT, encoding='utf-8') as handle:
        config = json.load(handle)['configById']
    three_d = config['3D!world']
    assert {'/scene_markers', '/tf'} <= set(three_d['topics'])
    assert three_d['followTf'] == 'world'
    urdf = [layer for layer in three_d['layers'].values()
            if layer['layerId'] == 'foxglove.Urdf']
    assert [layer['topic'] for layer in urdf] == ['/robot_description']
    raw = {c['topicPath'] for k, c in config.items() if k.startswith('RawMessages!')}
    assert '/plan' in raw
    image = config['Image!camera']['imageMode']
    named = set(three_d['topics']) | raw | {image['imageTopic'], image['calibrationTopic']}
    unknown = named - WORLD_TOPICS - GRAPH_TOPICS
    assert not unknown, f'the layout names topics nobody publishes: {sorted(unknown)}'
