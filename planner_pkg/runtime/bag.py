"""Write a rosbag2 folder (MCAP storage, CDR) from serialized messages, with no ROS at all.

The folder holds `metadata.yaml` (rosbag2 format version 8, what `ros2 bag info` reads) and
`<folder name>_0.mcap` (profile `ros2`, one schema per type with its `ros2msg` definition, one
channel per topic with its offered QoS and type hash, zstd chunks), written with the `mcap`
library. `flush()` closes the chunk in progress, flushes the file and rewrites metadata.yaml
(atomically) with the counts written so far: a process killed at any moment leaves every flushed
chunk on disk and a metadata.yaml that describes them. Such a file has no summary and no footer;
`ros2 bag` (its MCAP plugin scans a file without summary) and Foxglove open it as it is, and
`recover()` rewrites it complete for readers that need the footer (rosbags).
"""

from __future__ import annotations

from dataclasses import dataclass
import os
import threading
from typing import Dict, List, Mapping, Optional, Sequence

from mcap.writer import CompressionType, Writer
import yaml

__all__ = ['BagError', 'BagTopic', 'BagWriter', 'METADATA', 'VERSION', 'metadata_text',
           'qos_text']

METADATA = 'metadata.yaml'
VERSION = 8
LIBRARY = 'planner_pkg recorder'


class BagError(ValueError):
    """A bag cannot be written where or as asked."""


@dataclass(frozen=True)
class BagTopic:
    """One recorded topic: name, `pkg/msg/Type`, definition, RIHS01 hash, offered QoS text."""

    name: str
    msgtype: str
    definition: str
    type_hash: str = ''
    offered_qos: str = ''


def qos_text(profiles: Sequence[Mapping[str, object]]) -> str:
    """Return rosbag2's v8 `offered_qos_profiles` text for the publishers' QoS dicts."""
    return yaml.safe_dump([dict(p) for p in profiles], sort_keys=False).strip() if profiles \
        else ''


def metadata_text(mcap_name: str, topics: Sequence[BagTopic], counts: Mapping[str, int],
                  start_ns: int, end_ns: int) -> str:
    """Return the text of a rosbag2 metadata.yaml describing one MCAP file."""
    total = sum(counts.values())
    start = start_ns if total else 0
    duration = max(0, end_ns - start_ns) if total else 0
    info = {
        'version': VERSION,
        'storage_identifier': 'mcap',
        'duration': {'nanoseconds': duration},
        'starting_time': {'nanoseconds_since_epoch': start},
        'message_count': total,
        'topics_with_message_count': [
            {'topic_metadata': {'name': t.name, 'type': t.msgtype,
                                'serialization_format': 'cdr',
                                'offered_qos_profiles': t.offered_qos,
                                'type_description_hash': t.type_hash},
             'message_count': counts.get(t.name, 0)} for t in topics],
        'compression_format': '',
        'compression_mode': '',
        'relative_file_paths': [mcap_name],
        'files': [{'path': mcap_name, 'starting_time': {'nanoseconds_since_epoch': start},
                   'duration': {'nanoseconds': duration}, 'message_count': total}],
        'custom_data': {'writer': LIBRARY},
        'ros_distro': ros_distro(),
    }
    return yaml.safe_dump({'rosbag2_bagfile_information': info}, sort_keys=False)


def ros_distro() -> str:
    """Return $ROS_DISTRO ('' when unset): rosbag2 reads it from metadata and the MCAP file."""
    return os.environ.get('ROS_DISTRO', '')


def _write_atomically(path: str, text: str) -> None:
    tmp = f'{path}.tmp'
    with open(tmp, 'w', encoding='utf-8') as handle:
        handle.write(text)
    os.replace(tmp, path)


class BagWriter:
    """Write serialized CDR messages into a new rosbag2 MCAP folder; thread-safe."""

    def __init__(self, folder: str, chunk_size: int = 1 << 20,
                 compression: CompressionType = CompressionType.ZSTD) -> None:
        folder = os.path.abspath(folder)
        if os.path.exists(folder) and (not os.path.isdir(folder) or os.listdir(folder)):
            raise BagError(f'bag folder {folder} already exists and is not empty; give a new '
                           'folder (rosbag2 never writes into an old bag)')
        os.makedirs(folder, exist_ok=True)
        self.folder = folder
        self.mcap_name = f'{os.path.basename(folder)}_0.mcap'
        self._lock = threading.Lock()
        self._stream = open(os.path.join(folder, self.mcap_name), 'wb')
        self._writer = Writer(self._stream, chunk_size=chunk_size, compression=compression)
        self._writer.start(profile='ros2', library=LIBRARY)
        self._writer.add_metadata('rosbag2', {'ROS_DISTRO': ros_distro()})
        self._topics: Dict[str, BagTopic] = {}
        self._channels: Dict[str, int] = {}
        self._schemas: Dict[str, int] = {}
        self.counts: Dict[str, int] = {}
        self._sequence = 0
        self._start_ns: Optional[int] = None
        self._end_ns = 0
        self._described = -1
        self._closed = False
        self._refresh_metadata()

    @property
    def topics(self) -> List[BagTopic]:
        """Return the topics added so far, in order."""
        return list(self._topics.values())

    def add_topic(self, topic: BagTopic) -> None:
        """Add a topic (a channel, and its type's schema if new); raise BagError if it clashes."""
        with self._lock:
            known = self._topics.get(topic.name)
            if known is not None:
                if known.msgtype != topic.msgtype:
                    raise BagError(f'topic {topic.name} is already recorded as {known.msgtype}, '
                                   f'not {topic.msgtype}')
                return
            schema = self._schemas.get(topic.msgtype)
            if schema is None:
                schema = self._writer.register_schema(topic.msgtype, 'ros2msg',
                                                      topic.definition.encode('utf-8'))
                self._schemas[topic.msgtype] = schema
            metadata = {'offered_qos_profiles': topic.offered_qos,
                        'topic_type_hash': topic.type_hash}
            self._channels[topic.name] = self._writer.register_channel(
                topic.name, 'cdr', schema, metadata)
            self._topics[topic.name] = topic
            self.counts[topic.name] = 0

    def write(self, topic: str, stamp_ns: int, data: bytes) -> None:
        """Append one serialized message received at `stamp_ns`; raise BagError if unknown."""
        with self._lock:
            if self._closed:
                raise BagError(f'bag {self.folder} is closed')
            channel = self._channels.get(topic)
            if channel is None:
                raise BagError(f'topic {topic} was not added to the bag')
            self._writer.add_message(channel, log_time=stamp_ns, data=bytes(data),
                                     publish_time=stamp_ns, sequence=self._sequence)
            self._sequence += 1
            self.counts[topic] += 1
            self._start_ns = stamp_ns if self._start_ns is None else min(self._start_ns,
                                                                          stamp_ns)
            self._end_ns = max(self._end_ns, stamp_ns)

    def flush(self) -> None:
        """Write the chunk in progress to disk and describe everything written in metadata."""
        with self._lock:
            if self._closed:
                return
            self._writer.flush()
            self._refresh_metadata()

    def _refresh_metadata(self) -> None:
        state = self._sequence + len(self._topics) * (1 << 40)
        if state == self._described:
            return
        text = metadata_text(self.mcap_name, self.topics, self.counts,
                             self._start_ns or 0, self._end_ns)
        _write_atomically(os.path.join(self.folder, METADATA), text)
        self._described = state

    def close(self) -> None:
        """Finish the MCAP file (summary, footer) and write the final metadata.yaml."""
        with self._lock:
            if self._closed:
                return
            text = metadata_text(self.mcap_name, self.topics, self.counts,
                                 self._start_ns or 0, self._end_ns)
            self._writer.add_metadata('rosbag2', {'ROS_DISTRO': ros_distro(),
                                                  'serialized_metadata': text})
            self._writer.finish()
            self._stream.close()
            self._closed = True
            self._described = -1
            _write_atomically(os.path.join(self.folder, METADATA), text)
