"""launch/household.launch.py against the nodes it starts (launch_ros is not installable here).

The launch file is evaluated with small stand-ins for the `launch` and `launch_ros` classes it
uses that keep their semantics: a DeclareLaunchArgument sets its default only when the argument
was not given, an OpaqueFunction runs with the launch context, and a launch_ros Node turns into
the command line launch_ros builds (`-r __ns:=` with the namespace made absolute, one
`--params-file` per entry of `parameters`, a dict written as a `/**` YAML file, in order). The
parameters each node ends up with are then read by rclpy itself from that command line, so rcl
decides the precedence and which file keys reach a namespaced node. Checked: the four nodes and
the web console (unless console:=false) by their console-script names, every argument
documented and used, every parameter declared by its node, the params file winning over
arguments left at their defaults, explicit arguments winning over the file, and the namespace
reaching every node.
"""

import importlib
import importlib.util
import os
import shutil
import sys
import types

import pytest
import rclpy
from rclpy.node import Node as RclpyNode
from rosenv import REPO
import yaml

pytestmark = pytest.mark.ros  # the launch file imports ament_index_python

LAUNCH_FILE = os.path.join(REPO, 'launch', 'household.launch.py')
PLANNER_YAML = os.path.join(REPO, 'config', 'planner.yaml')
NODE_NAMES = ['executor', 'replanner', 'semantic_gate', 'summarizer']


class Context:
    """launch.LaunchContext: the launch configurations (the arguments given, then defaults)."""

    def __init__(self, given):
        self.launch_configurations = dict(given)


def perform(value, context):
    """Evaluate a substitution, a string or a list of them to text."""
    if isinstance(value, (list, tuple)):
        return ''.join(perform(v, context) for v in value)
    return value.perform(context) if hasattr(value, 'perform') else str(value)


class LaunchConfiguration:
    def __init__(self, name):
        self.name = name

    def perform(self, context):
        if self.name not in context.launch_configurations:
            raise KeyError(f'launch configuration {self.name!r} is not set')
        return context.launch_configurations[self.name]


class DeclareLaunchArgument:
    def __init__(self, name, default_value=None, description='', choices=None):
        self.name, self.default_value, self.description = name, default_value, description
        self.choices = choices

    def execute(self, context):
        if self.name not in context.launch_configurations:
            if self.default_value is None:
                raise KeyError(f'required launch argument {self.name!r} not given')
            context.launch_configurations[self.name] = perform(self.default_value, context)
        value = context.launch_configurations[self.name]
        if self.choices is not None and value not in self.choices:  # launch's own check
            raise ValueError(f'argument {self.name!r}: {value!r} is not one of {self.choices}')
        return []


class OpaqueFunction:
    def __init__(self, function):
        self.function = function

    def execute(self, context):
        return self.function(context) or []


class ParameterValue:
    """launch_ros ParameterValue: the text, YAML-typed and checked against value_type."""

    def __init__(self, value, value_type=None):
        self.value, self.value_type = value, value_type

    def evaluate(self, context):
        text = perform(self.value, context)
        if self.value_type is str:
            return text
        value = yaml.safe_load(text)
        if self.value_type is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, self.value_type):
            raise TypeError(f'{text!r} is not a {self.value_type.__name__}')
        return value


class Node:
    """launch_ros.actions.Node, executed into the node's command line."""

    def __init__(self, **kwargs):
        self.kwargs = kwargs

    def command(self, context, folder):
        kw = self.kwargs
        cmd = [kw['executable']] + [perform(a, context) for a in kw.get('arguments', [])]
        cmd += ['--ros-args', '-r', f'__node:={kw["name"]}']
        namespace = perform(kw.get('namespace', ''), context)
        cmd += ['-r', f'__ns:=/{namespace.strip("/")}']
        for index, entry in enumerate(kw.get('parameters', [])):
            if isinstance(entry, dict):
                path = os.path.join(folder, f'{kw["name"]}_{index}.yaml')
                values = {name: v.evaluate(context) if isinstance(v, ParameterValue) else v
                          for name, v in entry.items()}   # launch_ros takes plain values too
                with open(path, 'w', encoding='utf-8') as out:
                    yaml.safe_dump({'/**': {'ros__parameters': values}}, out)
            else:
                path = perform(entry, context)
            cmd += ['--params-file', path]
        return cmd


class LaunchDescription:
    def __init__(self, entities):
        self.entities = list(entities)


def load_launch_module(monkeypatch):
    modules = {
        'launch': {'LaunchDescription': LaunchDescription},
        'launch.actions': {'DeclareLaunchArgument': DeclareLaunchArgument,
                           'OpaqueFunction': OpaqueFunction},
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
    return launch_module


@pytest.fixture
def launch(monkeypatch):
    """Return run(given) -> (declared arguments, {node name: (Node, context)}) as launch does."""
    module = load_launch_module(monkeypatch)

    def run(given=None):
        description = module.generate_launch_description()
        assert isinstance(description, LaunchDescription)
        context = Context(given or {})
        pending, declared, nodes = list(description.entities), [], {}
        while pending:
            entity = pending.pop(0)
            if isinstance(entity, Node):
                nodes[entity.kwargs['name']] = entity
                continue
            if isinstance(entity, DeclareLaunchArgument):
                declared.append(entity)
            pending[:0] = entity.execute(context)
        return module, declared, nodes, context

    return run


def effective_parameters(node, context, folder):
    """Return the parameter values rclpy gives this node from its launch command line."""
    cmd = node.command(context, str(folder))
    ctx = rclpy.Context()
    rclpy.init(args=cmd, context=ctx)
    try:
        probe = RclpyNode(node.kwargs['name'], context=ctx,
                          automatically_declare_parameters_from_overrides=True)
        try:
            values = {name: p.value for name, p in probe.get_parameters_by_prefix('').items()}
            return probe.get_namespace(), values
        finally:
            probe.destroy_node()
    finally:
        rclpy.shutdown(context=ctx)


def write_params(folder, values_by_node, bare_keys=False):
    """Write a user's params file; keys `/**/<node>` (like planner.yaml) or bare node names."""
    path = os.path.join(str(folder), 'mine.yaml')
    data = {(name if bare_keys else f'/**/{name}'): {'ros__parameters': values}
            for name, values in values_by_node.items()}
    with open(path, 'w', encoding='utf-8') as out:
        yaml.safe_dump(data, out)
    return path


def node_params(node_name):
    module = importlib.import_module(f'planner_pkg.nodes.{node_name}')
    return {p.name: p for p in module.PARAMS}


def test_starts_the_four_nodes_and_the_console_by_console_script(launch):
    _, _, nodes, _ = launch()
    assert sorted(nodes) == sorted(NODE_NAMES + ['console'])
    for name, n in nodes.items():
        assert n.kwargs['package'] == 'planner_pkg' and n.kwargs['executable'] == name
    assert sorted(launch({'console': 'false'})[2]) == NODE_NAMES


def test_the_console_gets_its_port_and_the_graphs_namespace(launch, tmp_path):
    _, _, nodes, context = launch({'params_file': PLANNER_YAML, 'namespace': '/robot1'})
    where, values = effective_parameters(nodes['console'], context, tmp_path)
    assert where == '/robot1' and values['port'] == 8080   # the default, as bringup's
    if shutil.which('nice'):
        assert nodes['console'].kwargs['prefix'] == 'nice -n 10'   # a viewer goes last
    _, _, nodes, context = launch({'params_file': PLANNER_YAML, 'console_port': '8091'})
    assert effective_parameters(nodes['console'], context, tmp_path)[1]['port'] == 8091
    with pytest.raises(ValueError, match='console'):
        launch({'console': 'maybe'})
    _, _, nodes, context = launch({'console_port': 'eighty'})
    with pytest.raises(TypeError, match='eighty'):
        nodes['console'].command(context, str(tmp_path))


def test_every_argument_is_documented_and_used(launch):
    module, declared, _, _ = launch()
    for argument in declared:
        assert argument.description, f'{argument.name} has no description'
        assert argument.name in module.__doc__, f'{argument.name} missing from the module doc'
    # every argument given explicitly reaches some node's command line
    given = {a.name: 'true' if a.name in ('use_sim_time', 'gui') else '7.5'
             if a.name == 'replan_wait' else f'/x_{a.name}' for a in declared}
    given.update(sim_arm='false', console='true', console_port='8090')
    _, _, nodes, _ = launch(given)
    used = {'sim_arm'} if 'sim_arm' in launch({'sim_arm': 'true'})[2] else set()  # a node
    used |= {'console'} if 'console' not in launch({'console': 'false'})[2] else set()
    for n in nodes.values():
        for entry in n.kwargs['parameters']:
            if isinstance(entry, dict):
                used |= {v.value.name for v in entry.values() if isinstance(v, ParameterValue)}
            else:
                used.add(entry.name)
        used |= {a.name for a in n.kwargs['arguments'] if isinstance(a, LaunchConfiguration)}
        used.add(n.kwargs['namespace'].name)
    assert {a.name for a in declared} == used


def test_parameters_it_sets_are_declared_by_the_nodes_and_in_planner_yaml(launch):
    module, _, _, _ = launch()
    with open(PLANNER_YAML, encoding='utf-8') as stream:
        config = yaml.safe_load(stream)
    for name in NODE_NAMES + ['sim_arm', 'console']:
        declared = set(node_params(name)) | {'use_sim_time'}
        for argument, (_, receivers, _) in module.PARAMETER_ARGUMENTS.items():
            if name in receivers:
                assert argument in declared, f'{name}: launch sets undeclared {argument}'
        in_yaml = set(config.get(f'/**/{name}', {}).get('ros__parameters', {}))
        assert in_yaml <= declared, f'{name}: planner.yaml sets {in_yaml - declared}'


def test_the_params_file_wins_over_arguments_left_at_their_defaults(launch, tmp_path):
    mine = write_params(tmp_path, {
        'replanner': {'backend': 'scripted', 'strategy': 'cot', 'use_sim_time': True},
        'executor': {'sim': 'fake', 'replan_wait': 2.5, 'snapshot_dir': '/tmp/pictures'},
        'summarizer': {'backend': 'scripted', 'examples_file': 'kitchen'}})
    _, _, nodes, context = launch({'params_file': mine})
    _, replanner = effective_parameters(nodes['replanner'], context, tmp_path)
    assert (replanner['backend'], replanner['strategy'], replanner['use_sim_time']) == (
        'scripted', 'cot', True)
    _, executor = effective_parameters(nodes['executor'], context, tmp_path)
    assert (executor['sim'], executor['replan_wait'], executor['snapshot_dir']) == (
        'fake', 2.5, '/tmp/pictures')
    assert 'use_sim_time' not in executor or executor['use_sim_time'] is False
    _, summarizer = effective_parameters(nodes['summarizer'], context, tmp_path)
    assert (summarizer['backend'], summarizer['examples_file']) == ('scripted', 'kitchen')


def test_an_explicit_argument_wins_over_the_params_file(launch, tmp_path):
    mine = write_params(tmp_path, {
        'replanner': {'backend': 'scripted', 'strategy': 'cot'},
        'summarizer': {'backend': 'scripted'},
        'executor': {'sim': 'fake', 'gui': False}})
    _, _, nodes, context = launch({'params_file': mine, 'backend': 'embedding',
                                   'gui': 'true', 'use_sim_time': 'true'})
    _, replanner = effective_parameters(nodes['replanner'], context, tmp_path)
    assert (replanner['backend'], replanner['strategy']) == ('embedding', 'cot')
    _, summarizer = effective_parameters(nodes['summarizer'], context, tmp_path)
    assert summarizer['backend'] == 'embedding'
    _, executor = effective_parameters(nodes['executor'], context, tmp_path)
    assert (executor['sim'], executor['gui']) == ('fake', True)
    assert 'backend' not in executor  # an argument goes only to the nodes that declare it
    for name in NODE_NAMES:
        assert effective_parameters(nodes[name], context, tmp_path)[1]['use_sim_time'] is True


def test_a_badly_typed_argument_is_a_clear_error(launch, tmp_path):
    _, _, nodes, context = launch({'replan_wait': 'soon'})
    with pytest.raises(TypeError, match='soon'):
        nodes['executor'].command(context, str(tmp_path))


@pytest.mark.parametrize('namespace', ['/robot1', 'robot2'])
def test_the_namespace_reaches_every_node_with_planner_yaml(launch, tmp_path, namespace):
    _, _, nodes, context = launch({'params_file': PLANNER_YAML, 'namespace': namespace})
    with open(PLANNER_YAML, encoding='utf-8') as stream:
        config = yaml.safe_load(stream)
    for name in NODE_NAMES:
        where, values = effective_parameters(nodes[name], context, tmp_path)
        assert where == '/' + namespace.strip('/')
        wanted = config[f'/**/{name}']['ros__parameters']
        assert {k: values.get(k) for k in wanted} == wanted, f'{name} lost planner.yaml'


def test_a_file_keyed_by_bare_node_names_reaches_the_root_namespace_only(launch, tmp_path):
    """This is rcl's rule, and why planner.yaml uses `/**/<node>` keys (README says so)."""
    mine = write_params(tmp_path, {'executor': {'sim': 'fake'}}, bare_keys=True)
    _, _, nodes, context = launch({'params_file': mine})
    assert effective_parameters(nodes['executor'], context, tmp_path)[1]['sim'] == 'fake'
    _, _, nodes, context = launch({'params_file': mine, 'namespace': '/robot1'})
    assert 'sim' not in effective_parameters(nodes['executor'], context, tmp_path)[1]


def test_sim_arm_true_adds_the_simulated_arm_and_the_executor_drives_it(launch, tmp_path):
    _, _, nodes, context = launch({'params_file': PLANNER_YAML, 'sim': 'fake',
                                   'scene_file': 'kitchen'})
    assert 'sim_arm' not in nodes
    assert effective_parameters(nodes['executor'], context, tmp_path)[1]['arm'] == 'internal'
    _, _, nodes, context = launch({'params_file': PLANNER_YAML, 'sim_arm': 'true',
                                   'sim': 'fake', 'scene_file': 'kitchen',
                                   'namespace': '/robot1'})
    assert sorted(nodes) == sorted(NODE_NAMES + ['sim_arm', 'console'])
    assert nodes['sim_arm'].kwargs['executable'] == 'sim_arm'
    where, arm = effective_parameters(nodes['sim_arm'], context, tmp_path)
    assert where == '/robot1' and (arm['sim'], arm['scene_file']) == ('fake', 'kitchen')
    assert arm['publish_clock'] is True   # planner.yaml's /**/sim_arm section reached it
    _, executor = effective_parameters(nodes['executor'], context, tmp_path)
    assert executor['arm'] == 'external'
    with pytest.raises(ValueError, match='sim_arm'):
        launch({'sim_arm': 'yes'})
