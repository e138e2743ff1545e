"""Message definitions read from the installed .msg files are whole and exactly the types.

rosbags computes each type's RIHS01 hash from nothing but the definition text we embed; it
must equal the hash rosidl installed for the type, nested types and all.
"""

from __future__ import annotations

import importlib.util

import pytest
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from planner_pkg.runtime.msg_definitions import (
    SEPARATOR,
    DefinitionError,
    DefinitionSource,
    dependencies_of,
)

ALWAYS = ['std_msgs/msg/String', 'planner_msgs/msg/Plan', 'planner_msgs/msg/GateDecision',
          'planner_msgs/msg/Scene', 'planner_msgs/msg/PlannerStatus', 'rcl_interfaces/msg/Log',
          'rcl_interfaces/msg/ParameterEvent', 'diagnostic_msgs/msg/DiagnosticArray']
# The definitions come from the installed ROS packages' share folders (the ament index).
pytestmark = pytest.mark.ros

WORLD = ['tf2_msgs/msg/TFMessage', 'visualization_msgs/msg/MarkerArray',
         'sensor_msgs/msg/JointState', 'sensor_msgs/msg/Image', 'sensor_msgs/msg/CameraInfo']


def check_hash(msgtype: str) -> None:
    definition = DefinitionSource().get(msgtype)
    store = get_typestore(Stores.EMPTY)
    store.register(get_types_from_msg(definition.text, msgtype))
    assert definition.type_hash.startswith('RIHS01_')
    assert store.hash_rihs01(msgtype) == definition.type_hash


@pytest.mark.parametrize('msgtype', ALWAYS)
def test_the_embedded_definition_hashes_to_the_installed_type(msgtype):
    check_hash(msgtype)


@pytest.mark.parametrize('msgtype', WORLD)
def test_the_world_state_types_too(msgtype):
    if importlib.util.find_spec(msgtype.split('/')[0]) is None:
        pytest.skip(f'{msgtype.split("/")[0]} is not installed (the world-state topics bring it)')
    check_hash(msgtype)


def test_nested_types_follow_once_each_after_a_separator():
    text = DefinitionSource().get('planner_msgs/msg/Plan').text
    blocks = text.split(SEPARATOR + '\n')
    names = [b.split('\n', 1)[0] for b in blocks[1:]]
    assert names == ['MSG: std_msgs/msg/Header', 'MSG: planner_msgs/msg/PlacementStep',
                     'MSG: builtin_interfaces/msg/Time']
    assert blocks[0].startswith('# A complete plan')


def test_dependencies_of_reads_field_types_not_constants_or_comments():
    text = ('# Header header (a comment)\nHeader header\nuint8 MODE=1\nstring<=8 name\n'
            'PlacementStep[] steps\ngeometry_msgs/Pose[3] poses\nint32[] values\n')
    assert dependencies_of(text, 'planner_msgs') == [
        'std_msgs/msg/Header', 'planner_msgs/msg/PlacementStep', 'geometry_msgs/msg/Pose']


def test_an_unknown_type_is_a_clear_error():
    source = DefinitionSource()
    with pytest.raises(DefinitionError, match='not installed'):
        source.get('no_such_msgs/msg/Thing')
    with pytest.raises(DefinitionError, match='no definition of std_msgs/msg/Nothing'):
        source.get('std_msgs/msg/Nothing')
    with pytest.raises(DefinitionError, match='not a message type name'):
        source.get('String')
    assert source.find('no_such_msgs/msg/Thing') is None
