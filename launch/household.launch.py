"""Launch the household tidying graph: summarizer, semantic_gate, replanner and executor.

With `sim_arm:=true` a fifth node, sim_arm, owns the simulated world and serves `pick_place`;
the executor drives it as it would drive a real robot's action server. The web console (the
`console` node, a viser page at http://127.0.0.1:<console_port>) starts too unless
`console:=false`, as with `bringup`; it runs at a lower CPU priority (`nice`) where it can.

Arguments (`ros2 launch planner_pkg household.launch.py --show-args` lists them):
  params_file      parameter file keyed by node name (default: the installed planner.yaml)
  namespace        namespace of all four nodes and so of every topic and service, e.g.
                   /robot1 (default: '' = the root namespace)
  use_sim_time     follow /clock instead of the wall clock (default: the params file's, false)
  backend          planner and summary backend: auto, embedding, gemini, openai, local,
                   scripted, replay (default: the params file's; planner.yaml: auto)
  strategy         prompting strategy of an LLM backend (planner.yaml: few_shot)
  scene_file       scene under config/scenes/ or a path (planner.yaml: living_room)
  examples_file    example placements under config/examples/ or a path (planner.yaml:
                   living_room)
  arm              internal (the simulated arm in the executor) or external (any pick_place
                   action server: sim_arm:=true, or your robot's) (planner.yaml: internal)
  sim_arm          true: also start the sim_arm node (the PyBullet world as the pick_place
                   server) and run the executor with arm:=external (default: false)
  console          true: also start the web console node (default: true, as bringup)
  console_port     port of the console's page (default: 8080; the next free one if taken)
  sim              pybullet or fake (planner.yaml: pybullet)
  gui              open the PyBullet GUI (planner.yaml: false)
  replan_wait      longest wait in seconds at an action boundary while replanning
                   (planner.yaml: 10)
  snapshot_dir     folder for a PNG after every step (planner.yaml: '' = none)
  log_level        ROS log level of every node (default: info)

Precedence: the params file wins. A parameter argument (use_sim_time, backend ... snapshot_dir)
left at its empty default sets nothing, so the node takes the value of params_file (or its own
default); only an argument given on the command line, e.g. `backend:=scripted`, overrides the
file, and then for every node that has that parameter.

Then talk to it: `ros2 topic pub --once /user_feedback std_msgs/msg/String
"{data: 'put the toys on the shelf'}"`, or `ros2 run planner_pkg say "put the toys on the shelf"`
(with a namespace: `/robot1/user_feedback`, `say --namespace /robot1 "..."`).
"""

import os
import shutil

from ament_index_python.packages import get_package_share_directory
from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue

from launch import LaunchDescription
from planner_pkg.nodes.companions import CONSOLE_NICE as NICE
from planner_pkg.nodes.companions import DEFAULT_PORT

NODES = ('executor', 'replanner', 'semantic_gate', 'summarizer')
SIM_ARM = 'sim_arm'
WORLD = ('executor', SIM_ARM)   # the world's owner: the executor, or sim_arm with sim_arm:=true
CONSOLE = 'console'
# Parameter arguments: name -> (type, the nodes that take it, description). Empty = not given.
PARAMETER_ARGUMENTS = {
    'use_sim_time': (bool, NODES + (SIM_ARM,),
                     'Follow /clock instead of the wall clock (true/false).'),
    'arm': (str, ('executor',), 'internal: the simulated arm in the executor; external: any '
            'pick_place action server.'),
    'backend': (str, ('replanner', 'summarizer'), 'Planner and summary backend: auto, '
                'embedding, gemini, openai, local, scripted, replay.'),
    'strategy': (str, ('replanner',), 'Prompting strategy: few_shot, self_consistency, cot, '
                 'iterative_cot, least_to_most.'),
    'scene_file': (str, WORLD, 'Scene under config/scenes/ or a path.'),
    'examples_file': (str, ('summarizer',), 'Example placements under config/examples/ or a '
                      'path.'),
    'sim': (str, WORLD, 'World of the executor: pybullet or fake.'),
    'gui': (bool, WORLD, 'Open the PyBullet GUI (true/false).'),
    'replan_wait': (float, ('executor',), 'Longest wait (s) at an action boundary while the '
                    'replanner plans.'),
    'snapshot_dir': (str, ('executor',), 'Folder for a PNG after every step.'),
}
NOT_GIVEN = ''


def generate_launch_description():
    """Return the launch arguments and the nodes of the tidying graph (and the console)."""
    share = get_package_share_directory('planner_pkg')
    arguments = [
        DeclareLaunchArgument('params_file',
                              default_value=os.path.join(share, 'config', 'planner.yaml'),
                              description='Parameter file keyed by node name (/**/<node> '
                              'reaches the nodes in any namespace).'),
        DeclareLaunchArgument('namespace', default_value='',
                              description="Namespace of every node, e.g. /robot1 ('' = root)."),
        DeclareLaunchArgument('log_level', default_value='info',
                              description='ROS log level of every node.'),
        DeclareLaunchArgument('sim_arm', default_value='false', choices=['true', 'false'],
                              description='true: also start sim_arm (the simulated world as '
                              'the pick_place server) and run the executor with arm:=external.'),
        DeclareLaunchArgument('console', default_value='true', choices=['true', 'false'],
                              description='true: also start the web console node (viser).'),
        DeclareLaunchArgument('console_port', default_value=str(DEFAULT_PORT),
                              description="Port of the console's page (the next free one if "
                              'taken).'),
    ]
    arguments += [
        DeclareLaunchArgument(name, default_value=NOT_GIVEN,
                              description=f'{text} Empty (the default): the params file decides.')
        for name, (_, _, text) in PARAMETER_ARGUMENTS.items()]
    return LaunchDescription(arguments + [OpaqueFunction(function=launch_nodes)])


def launch_nodes(context):
    """Return the nodes; only the parameter arguments given explicitly override the file.

    Runs when the launch arguments are known, so an argument left empty is left out and
    `params_file` keeps its value for that key.
    """
    given = {name for name in PARAMETER_ARGUMENTS
             if context.launch_configurations.get(name, NOT_GIVEN) != NOT_GIVEN}
    sim_arm = context.launch_configurations.get('sim_arm', 'false') == 'true'
    log_args = ['--ros-args', '--log-level', LaunchConfiguration('log_level')]
    nodes = []
    for executable in NODES + ((SIM_ARM,) if sim_arm else ()):
        overrides = {name: ParameterValue(LaunchConfiguration(name), value_type=kind)
                     for name, (kind, receivers, _) in PARAMETER_ARGUMENTS.items()
                     if name in given and executable in receivers}
        if sim_arm and executable == 'executor':
            overrides['arm'] = 'external'   # sim_arm owns the world; the executor drives it
        parameters = [LaunchConfiguration('params_file')] + ([overrides] if overrides else [])
        nodes.append(Node(package='planner_pkg', executable=executable, name=executable,
                          namespace=LaunchConfiguration('namespace'), output='screen',
                          emulate_tty=True, arguments=log_args, parameters=parameters))
    if context.launch_configurations.get('console', 'true') == 'true':
        nodes.append(console_node(log_args))
    return nodes


def console_node(log_args):
    """Return the web console's node: the graph's namespace, its port, a lower CPU priority."""
    port = {'port': ParameterValue(LaunchConfiguration('console_port'), value_type=int)}
    nice = f'nice -n {NICE}' if shutil.which('nice') else None
    return Node(package='planner_pkg', executable=CONSOLE, name=CONSOLE,
                namespace=LaunchConfiguration('namespace'), output='screen', emulate_tty=True,
                arguments=log_args, parameters=[LaunchConfiguration('params_file'), port],
                prefix=nice)
