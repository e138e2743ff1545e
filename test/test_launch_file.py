"""launch/household.launch.py against the nodes it starts (launch_ros is not installable here).

The launch file is evaluated with minimal stand-ins for the `launch` and `launch_ros` classes
it uses; the test then checks what a ROS user relies on: the four nodes by their console-script
names, every launch argument documented and used, and every parameter it sets declared by
the node that receives it, and by planner.yaml.
"""

import importlib
import importlib.util
import os
import sys
import types

import pytest
from rosenv import REPO
import yaml

pytestmark = pytest.mark.ros  # the launch file imports ament_index_python

LAUNCH_FILE = os.path.join(REPO, 'launch', 'household.launch.py')


class Recorder:
    """Remember constructor arguments."""

    def __init__(self, *args, **kwargs):
        self.args, self.kwargs = args, kwargs


class LaunchConfiguration(Recorder):
    pass


class DeclareLaunchArgument(Recorder):
    pass


class Node(Recorder):
    pass


class ParameterValue(Recorder):
    pass


class LaunchDescription(Recorder):
    pass


@pytest.fixture
def description(monkeypatch):
    modules = {
        'launch': {'LaunchDescription': LaunchDescription},
        'launch.actions': {'DeclareLaunchArgument': DeclareLaunchArgument},
        'launch.substitutions': {'LaunchConfiguration': LaunchConfiguration},
        'launch_ros': {},
        'launch_ros.actions': {'Node': Node},
        'launch_ros.parameter_descriptions': {'ParameterValue': ParameterValue},
    }
    for name, attributes in modules.items():
        module = types.ModuleType(name)
        module.__dict__.update(attributes)
        monkeypatch.setitem(sys.modules, name, module)
    spec = importlib.util.spec_from_file_location('household_launch', LAUNCH_FILE)
    launch_module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(launch_module)
    result = launch_module.generate_launch_description()
    assert isinstance(result, LaunchDescription)
    return launch_module, result.args[0]


def node_params(node_name):
    module = importlib.import_module(f'planner_pkg.nodes.{node_name}')
    return {p.name: p for p in module.PARAMS}


def test_starts_the_four_nodes_by_console_script(description):
    _, entities = description
    nodes = [e for e in entities if isinstance(e, Node)]
    assert sorted(n.kwargs['executable'] for n in nodes) == [
        'executor', 'replanner', 'semantic_gate', 'summarizer']
    for n in nodes:
        assert n.kwargs['package'] == 'planner_pkg' and n.kwargs['name'] == n.kwargs['executable']


def test_every_argument_is_documented_and_used(description):
    module, entities = description
    declared = {e.args[0] for e in entities if isinstance(e, DeclareLaunchArgument)}
    for e in entities:
        if isinstance(e, DeclareLaunchArgument):
            assert e.kwargs.get('description'), f'{e.args[0]} has no description'
            assert e.args[0] in module.__doc__, f'{e.args[0]} missing from the module doc'
    used = set()
    for n in (e for e in entities if isinstance(e, Node)):
        for params in n.kwargs['parameters']:
            if isinstance(params, dict):
                used |= {v.args[0].args[0] for v in params.values()}
        used |= {a.args[0] for a in n.kwargs['arguments'] if isinstance(a, LaunchConfiguration)}
    used.add('params_file')
    assert declared == used


def test_parameters_it_sets_are_declared_by_the_nodes_and_in_planner_yaml(description):
    _, entities = description
    with open(os.path.join(REPO, 'config', 'planner.yaml'), encoding='utf-8') as stream:
        config = yaml.safe_load(stream)
    for n in (e for e in entities if isinstance(e, Node)):
        name = n.kwargs['executable']
        declared = node_params(name)
        for params in n.kwargs['parameters']:
            if isinstance(params, dict):
                unknown = set(params) - set(declared)
                assert not unknown, f'{name}: launch sets undeclared {sorted(unknown)}'
        in_yaml = set(config[name]['ros__parameters'])
        assert in_yaml <= set(declared), f'{name}: planner.yaml sets {in_yaml - set(declared)}'
