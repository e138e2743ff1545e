"""Launch the household tidying graph: summarizer, semantic_gate, replanner and executor.

Arguments (`ros2 launch planner_pkg household.launch.py --show-args` lists them):
  params_file      parameter file keyed by node name (default: the installed planner.yaml)
  backend          planner and summary backend: auto, embedding, gemini, openai, local,
                   scripted, replay (default: auto = gemini when a key is set, else embedding)
  strategy         prompting strategy of an LLM backend (default: few_shot)
  scene_file       scene under config/scenes/ or a path (default: living_room)
  examples_file    example placements under config/examples/ or a path (default: living_room)
  sim              pybullet or fake (default: pybullet)
  gui              open the PyBullet GUI (default: false)
  replan_wait      longest wait in seconds at an action boundary while replanning (default: 10)
  snapshot_dir     folder for a PNG after every step, '' for none (default: '')
  log_level        ROS log level of every node (default: info)

Then talk to it: `ros2 topic pub --once /user_feedback std_msgs/msg/String
"{data: 'put the toys on the shelf'}"`, or `ros2 run planner_pkg say "put the toys on the shelf"`.
"""

import os

from ament_index_python.packages import get_package_share_directory
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue

from launch import LaunchDescription


def generate_launch_description():
    """Return the four nodes of the tidying graph with their documented arguments."""
    share = get_package_share_directory('planner_pkg')
    arguments = [
        DeclareLaunchArgument('params_file',
                              default_value=os.path.join(share, 'config', 'planner.yaml'),
                              description='Parameter file keyed by node name.'),
        DeclareLaunchArgument('backend', default_value='auto',
                              description='Planner and summary backend: auto, embedding, '
                              'gemini, openai, local, scripted, replay.'),
        DeclareLaunchArgument('strategy', default_value='few_shot',
                              description='Prompting strategy: few_shot, self_consistency, '
                              'cot, iterative_cot, least_to_most.'),
        DeclareLaunchArgument('scene_file', default_value='living_room',
                              description='Scene under config/scenes/ or a path.'),
        DeclareLaunchArgument('examples_file', default_value='living_room',
                              description='Example placements under config/examples/ or a path.'),
        DeclareLaunchArgument('sim', default_value='pybullet',
                              description='World of the executor: pybullet or fake.'),
        DeclareLaunchArgument('gui', default_value='false',
                              description='Open the PyBullet GUI.'),
        DeclareLaunchArgument('replan_wait', default_value='10.0',
                              description='Longest wait (s) at an action boundary while the '
                              'replanner plans.'),
        DeclareLaunchArgument('snapshot_dir', default_value='',
                              description="Folder for a PNG after every step ('' = none)."),
        DeclareLaunchArgument('log_level', default_value='info',
                              description='ROS log level of every node.'),
    ]
    params_file = LaunchConfiguration('params_file')
    log_args = ['--ros-args', '--log-level', LaunchConfiguration('log_level')]

    def node(executable, overrides):
        return Node(package='planner_pkg', executable=executable, name=executable,
                    output='screen', emulate_tty=True, arguments=log_args,
                    parameters=[params_file, overrides])

    backend = ParameterValue(LaunchConfiguration('backend'), value_type=str)
    return LaunchDescription(arguments + [
        node('executor', {
            'scene_file': ParameterValue(LaunchConfiguration('scene_file'), value_type=str),
            'sim': ParameterValue(LaunchConfiguration('sim'), value_type=str),
            'gui': ParameterValue(LaunchConfiguration('gui'), value_type=bool),
            'replan_wait': ParameterValue(LaunchConfiguration('replan_wait'), value_type=float),
            'snapshot_dir': ParameterValue(LaunchConfiguration('snapshot_dir'), value_type=str),
        }),
        node('replanner', {
            'backend': backend,
            'strategy': ParameterValue(LaunchConfiguration('strategy'), value_type=str),
        }),
        node('semantic_gate', {}),
        node('summarizer', {
            'backend': backend,
            'examples_file': ParameterValue(LaunchConfiguration('examples_file'),
                                            value_type=str),
        }),
    ])
