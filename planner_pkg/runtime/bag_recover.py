"""Make a rosbag2 MCAP folder cut short (SIGKILL, power loss) complete again.

A recorder killed mid-run leaves its MCAP file without summary and footer, and perhaps half a
chunk at the end. `recover(folder)` reads the file front to back with the `mcap` library's
stream reader, keeps every record of every complete chunk, and writes the same messages into a
complete file (summary, footer) with a fresh metadata.yaml, replacing the cut one. The result
is what the recorder would have written had it been stopped after its last flushed chunk.
"""

from __future__ import annotations

from dataclasses import dataclass
import os
import shutil
import struct
import tempfile
from typing import Dict, Iterator, List, Tuple

from mcap.exceptions import McapError
from mcap.records import Channel, Footer, Message, Schema
from mcap.stream_reader import StreamReader

from planner_pkg.runtime.bag import METADATA, BagError, BagTopic, BagWriter

__all__ = ['Recovered', 'flushed_messages', 'mcap_file', 'recover']


@dataclass(frozen=True)
class Recovered:
    """What `recover` found: messages kept, whether the file was complete already."""

    messages: int
    complete: bool


def mcap_file(folder: str) -> str:
    """Return the one `.mcap` file of a bag folder; raise BagError if there is none."""
    names = sorted(n for n in os.listdir(folder) if n.endswith('.mcap'))
    if not names:
        raise BagError(f'{folder} holds no .mcap file')
    return os.path.join(folder, names[0])


def flushed_messages(path: str) -> Tuple[List[BagTopic], List[Tuple[str, int, bytes]], bool]:
    """Return (topics, (topic, log time, data) in file order, complete) of an MCAP file."""
    schemas: Dict[int, Schema] = {}
    channels: Dict[int, BagTopic] = {}
    messages: List[Tuple[str, int, bytes]] = []
    complete = False
    with open(path, 'rb') as handle:
        try:
            for record in _records(handle):
                if isinstance(record, Schema):
                    schemas[record.id] = record
                elif isinstance(record, Channel):
                    channels[record.id] = _topic(record, schemas)
                elif isinstance(record, Message) and record.channel_id in channels:
                    messages.append((channels[record.channel_id].name, record.log_time,
                                     record.data))
                elif isinstance(record, Footer):
                    complete = True
        except (McapError, EOFError, struct.error, ValueError, KeyError):
            pass  # the cut: everything before it is kept
    return list(channels.values()), messages, complete


def _records(handle) -> Iterator[object]:
    yield from StreamReader(handle, validate_crcs=True).records


def _topic(channel: Channel, schemas: Dict[int, Schema]) -> BagTopic:
    schema = schemas[channel.schema_id]
    return BagTopic(channel.topic, schema.name, schema.data.decode('utf-8'),
                    channel.metadata.get('topic_type_hash', ''),
                    channel.metadata.get('offered_qos_profiles', ''))


def recover(folder: str) -> Recovered:
    """Rewrite a cut bag in `folder` complete, in place; leave a complete one untouched."""
    folder = os.path.abspath(folder)
    path = mcap_file(folder)
    topics, messages, complete = flushed_messages(path)
    if complete:
        return Recovered(len(messages), True)
    scratch = tempfile.mkdtemp(prefix='.recover-', dir=folder)
    try:
        target = os.path.join(scratch, os.path.basename(folder))
        writer = BagWriter(target)
        for topic in topics:
            writer.add_topic(topic)
        for name, stamp, data in messages:
            writer.write(name, stamp, data)
        writer.close()
        os.replace(os.path.join(target, writer.mcap_name), path)
        os.replace(os.path.join(target, METADATA), os.path.join(folder, METADATA))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return Recovered(len(messages), False)
