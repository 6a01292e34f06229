"""Bag inspection and recovery: `bakebot-bag-info BAG` (like `ros2 bag info`) and `bakebot-bag-reindex BAG`
(like `ros2 bag reindex`: rebuilds metadata.yaml and the MCAP summary of a bag cut short by SIGKILL or power loss,
keeping every complete chunk).
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

from rosbags.rosbag2 import Reader, StoragePlugin, Writer

from bakebot_bringup import paths
from bakebot_bringup.bagging import build_typestore


@dataclass
class BagSummary:
    """What `bakebot-bag-info` prints."""

    path: str
    storage: str
    messages: int
    duration_s: float
    start_ns: int
    topics: dict[str, dict] = field(default_factory=dict)

    def to_dict(self) -> dict:
        """JSON-ready form."""
        return self.__dict__.copy()


def mcap_file(bag: Path) -> Path:
    """The .mcap file of a bag directory (or the file itself)."""
    bag = Path(bag)
    if bag.is_file():
        return bag
    files = sorted(bag.glob('*.mcap'))
    if not files:
        raise FileNotFoundError(f'no .mcap file in {bag}')
    return files[0]


def summarize(bag: Path) -> BagSummary:
    """Read a bag with rosbags and count messages per topic."""
    with Reader(bag) as reader:
        topics = {}
        for conn in reader.connections:
            entry = topics.setdefault(conn.topic, {'type': conn.msgtype, 'count': 0})
            entry['count'] += conn.msgcount
        return BagSummary(path=str(bag), storage='mcap' if list(Path(bag).glob('*.mcap')) or str(bag).endswith('.mcap') else 'sqlite3',
                          messages=reader.message_count, duration_s=reader.duration / 1e9,
                          start_ns=reader.start_time, topics=topics)


def count_with_mcap(bag: Path) -> Counter:
    """Message counts per topic read by the independent `mcap` reader (a cross-check of rosbags)."""
    from mcap.reader import make_reader
    counts: Counter = Counter()
    with open(mcap_file(bag), 'rb') as fh:
        for _schema, channel, _message in make_reader(fh).iter_messages():
            counts[channel.topic] += 1
    return counts


@dataclass
class RecoveredRecords:
    """Schemas, channels and messages read from the intact part of an MCAP file."""

    schemas: dict = field(default_factory=dict)
    channels: dict = field(default_factory=dict)
    messages: list = field(default_factory=list)
    complete_chunks: int = 0
    stopped_reason: str = ''


def read_intact_records(path: Path) -> RecoveredRecords:
    """Stream an MCAP file record by record and keep everything up to the first damaged record."""
    from mcap.records import Channel, Chunk, Message, Schema
    from mcap.stream_reader import StreamReader, breakup_chunk
    rec = RecoveredRecords()
    with open(path, 'rb') as fh:
        reader = StreamReader(fh, skip_magic=False, emit_chunks=True)
        try:
            for record in reader.records:
                items = [record]
                if isinstance(record, Chunk):
                    items = list(breakup_chunk(record, validate_crc=True))
                    rec.complete_chunks += 1
                for item in items:
                    if isinstance(item, Schema):
                        rec.schemas[item.id] = item
                    elif isinstance(item, Channel):
                        rec.channels[item.id] = item
                    elif isinstance(item, Message):
                        rec.messages.append(item)
        except Exception as exc:  # noqa: BLE001 - a truncated tail ends the intact part
            rec.stopped_reason = f'{type(exc).__name__}: {exc}'
    return rec


def reindex(bag: Path, typestore=None) -> dict:
    """Rewrite a bag from its intact records with a fresh summary and metadata.yaml; return figures."""
    bag = Path(bag)
    source = mcap_file(bag)
    rec = read_intact_records(source)
    if not rec.channels:
        raise ValueError(f'{source}: no intact channel records to recover ({rec.stopped_reason or "empty"})')
    typestore = typestore or build_typestore(paths.interface_dirs())
    tmp_root = Path(tempfile.mkdtemp(prefix='reindex-', dir=bag.parent if bag.is_dir() else source.parent))
    out_dir = tmp_root / (bag.name if bag.is_dir() else source.stem)
    writer = Writer(out_dir, version=9, storage_plugin=StoragePlugin.MCAP)
    writer.open()
    conns = {}
    for cid, channel in rec.channels.items():
        schema = rec.schemas.get(channel.schema_id)
        msgtype = schema.name if schema else ''
        try:
            conns[cid] = writer.add_connection(channel.topic, msgtype, typestore=typestore)
        except Exception:  # noqa: BLE001 - a type we do not know: keep its own definition
            conns[cid] = writer.add_connection(channel.topic, msgtype,
                                               msgdef=schema.data.decode() if schema else '',
                                               rihs01='')
    rec.messages.sort(key=lambda m: m.log_time)
    for msg in rec.messages:
        if msg.channel_id in conns:
            writer.write(conns[msg.channel_id], msg.log_time, msg.data)
    writer.close()
    # replace the damaged bag by the rebuilt one, keeping the original file name
    target_dir = bag if bag.is_dir() else source.parent
    backup = source.with_suffix('.mcap.damaged')
    source.rename(backup)
    rebuilt = next(out_dir.glob('*.mcap'))
    shutil.move(str(rebuilt), str(source))
    meta = (out_dir / 'metadata.yaml').read_text().replace(rebuilt.name, source.name)
    (target_dir / 'metadata.yaml').write_text(meta)
    shutil.rmtree(tmp_root, ignore_errors=True)
    return {'bag': str(bag), 'messages_recovered': len(rec.messages), 'complete_chunks': rec.complete_chunks,
            'topics': len(rec.channels), 'stopped_at': rec.stopped_reason, 'damaged_copy': str(backup)}


def info_main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-bag-info`."""
    parser = argparse.ArgumentParser(prog='bakebot-bag-info', description='Summarize a rosbag2 bag.')
    parser.add_argument('bag', type=Path)
    parser.add_argument('--json', action='store_true')
    parser.add_argument('--check', action='store_true', help='also count with the independent mcap reader')
    opts = parser.parse_args(argv)
    try:
        summary = summarize(opts.bag)
    except Exception as exc:  # noqa: BLE001 - report any unreadable bag plainly
        print(f'bakebot-bag-info: cannot read {opts.bag}: {exc} (try bakebot-bag-reindex)', file=sys.stderr)
        return 1
    data = summary.to_dict()
    if opts.check:
        data['mcap_counts'] = dict(count_with_mcap(opts.bag))
    if opts.json:
        print(json.dumps(data))
        return 0
    print(f'Bag:        {summary.path}\nStorage:    {summary.storage}\nDuration:   {summary.duration_s:.3f} s\n'
          f'Messages:   {summary.messages}\nTopics:')
    for topic, entry in sorted(summary.topics.items()):
        extra = f'  (mcap: {data["mcap_counts"].get(topic, 0)})' if opts.check else ''
        print(f'  {topic:32s} {entry["type"]:45s} {entry["count"]:8d}{extra}')
    return 0


def reindex_main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-bag-reindex`."""
    parser = argparse.ArgumentParser(prog='bakebot-bag-reindex', description=__doc__.splitlines()[1])
    parser.add_argument('bag', type=Path, nargs='+')
    parser.add_argument('--json', action='store_true')
    opts = parser.parse_args(argv)
    code = 0
    for bag in opts.bag:
        try:
            result = reindex(bag)
        except (OSError, ValueError) as exc:
            print(f'bakebot-bag-reindex: {bag}: {exc}', file=sys.stderr)
            code = 1
            continue
        print(json.dumps(result) if opts.json else
              f'{bag}: recovered {result["messages_recovered"]} messages from {result["complete_chunks"]} '
              f'complete chunks on {result["topics"]} topics')
    return code


if __name__ == '__main__':
    sys.exit(info_main())
