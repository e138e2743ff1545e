"""BagWriter refuses what would lose or mix data, and describes what it wrote (no ROS needed)."""

from __future__ import annotations

import pytest
import yaml

from planner_pkg.runtime.bag import BagError, BagTopic, BagWriter
from planner_pkg.runtime.bag_recover import flushed_messages, recover

STRING = BagTopic('/chatter', 'std_msgs/msg/String', 'string data\n')
# 'hi' as CDR (little endian): encapsulation, length 3, text, NUL
HI = b'\x00\x01\x00\x00\x03\x00\x00\x00hi\x00'


def info(folder) -> dict:
    return yaml.safe_load((folder / 'metadata.yaml').read_text())['rosbag2_bagfile_information']


def test_an_old_bag_folder_is_refused_and_left_alone(tmp_path):
    (tmp_path / 'old.txt').write_text('keep me')
    with pytest.raises(BagError, match='already exists and is not empty'):
        BagWriter(str(tmp_path))
    assert (tmp_path / 'old.txt').read_text() == 'keep me'


def test_unknown_topics_and_type_clashes_are_refused(tmp_path):
    writer = BagWriter(str(tmp_path / 'bag'))
    writer.add_topic(STRING)
    writer.add_topic(STRING)  # the same again is fine
    with pytest.raises(BagError, match='already recorded as std_msgs/msg/String'):
        writer.add_topic(BagTopic('/chatter', 'std_msgs/msg/Int32', 'int32 data\n'))
    with pytest.raises(BagError, match='was not added'):
        writer.write('/other', 1, HI)
    writer.close()
    with pytest.raises(BagError, match='is closed'):
        writer.write('/chatter', 2, HI)


def test_metadata_follows_every_flush_and_the_close(tmp_path):
    folder = tmp_path / 'bag'
    writer = BagWriter(str(folder))
    assert info(folder)['message_count'] == 0
    writer.add_topic(STRING)
    for stamp in (10, 20, 35):
        writer.write('/chatter', stamp, HI)
    assert info(folder)['message_count'] == 0  # not flushed yet
    writer.flush()
    described = info(folder)
    assert described['message_count'] == 3 and described['duration']['nanoseconds'] == 25
    assert described['starting_time']['nanoseconds_since_epoch'] == 10
    assert described['relative_file_paths'] == ['bag_0.mcap']
    # what rosbag2's metadata reader requires of format version 8
    assert described['version'] == 8 and isinstance(described['ros_distro'], str)
    topic = described['topics_with_message_count'][0]['topic_metadata']
    assert set(topic) == {'name', 'type', 'serialization_format', 'offered_qos_profiles',
                          'type_description_hash'}
    assert {'compression_format', 'compression_mode', 'files', 'custom_data'} <= set(described)
    topics, kept, complete = flushed_messages(str(folder / 'bag_0.mcap'))
    assert [t.name for t in topics] == ['/chatter'] and len(kept) == 3 and not complete
    writer.write('/chatter', 40, HI)
    writer.close()
    assert info(folder)['topics_with_message_count'][0]['message_count'] == 4
    assert flushed_messages(str(folder / 'bag_0.mcap'))[2]  # footer written
    assert recover(str(folder)).complete  # nothing to do on a closed bag
