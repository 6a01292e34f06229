"""Bag inspection and recovery: `bakebot-bag-info BAG` (like `ros2 bag info`) and `bakebot-bag-reindex BAG`
(like `ros2 bag reindex`: rebuilds metadata.yaml and the MCAP summary of a bag cut short by SIGKILL or power loss,
keeping every complete chunk and each topic's offered QoS).

`bakebot-bag-info BAG --check` also tells whether the bag is honest (see :func:`check_bag`): both readers count the
same messages, every topic has its offered QoS (a latched one transient_local), and the Duration agrees with the
span of the recipe's statuses (at most the recorder's pre-roll before the first, its linger after the last).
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

import yaml
from rosbags.interfaces import QosDurability
from rosbags.rosbag2 import Reader, StoragePlugin, Writer
from rosbags.rosbag2.metadata import parse_qos

from bakebot_bringup import paths
from bakebot_bringup.bagging import (META_LINGER_S, META_PREROLL_S, META_RECIPE_ID, TERMINAL_STATES,
                                     build_typestore)

STATUS_TOPIC = '/bakebot/status'
LATCHED_TOPICS = ('/robot_description',)
DEFAULT_PREROLL_S, DEFAULT_LINGER_S = 3.0, 1.0   # the recorder's defaults, for bags without custom_data
SLACK_S = 1.0          # timer and delivery delays allowed on top of pre-roll and linger
STAMP_SPREAD_S = 2.0   # most a status's reception time may drift from its header stamp across the bag


@dataclass
class BagSummary:
    """What `bakebot-bag-info` prints."""

    path: str
    storage: str
    messages: int
    duration_s: float
    start_ns: int
    topics: dict[str, dict] = field(default_factory=dict)
    custom_data: dict[str, str] = field(default_factory=dict)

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


def custom_data(bag: Path) -> dict[str, str]:
    """metadata.yaml's custom_data (empty for a bare .mcap file or a bag without it)."""
    meta = Path(bag) / 'metadata.yaml'
    if not meta.is_file():
        return {}
    info = yaml.safe_load(meta.read_text(encoding='utf-8')).get('rosbag2_bagfile_information', {})
    return {str(k): str(v) for k, v in (info.get('custom_data') or {}).items()}


def summarize(bag: Path) -> BagSummary:
    """Read a bag with rosbags and count messages per topic."""
    with Reader(bag) as reader:
        topics = {}
        for conn in reader.connections:
            entry = topics.setdefault(conn.topic, {'type': conn.msgtype, 'count': 0, 'durability': []})
            entry['count'] += conn.msgcount
            entry['durability'] += [q.durability.name.lower() for q in conn.ext.offered_qos_profiles]
        storage = 'mcap' if list(Path(bag).glob('*.mcap')) or str(bag).endswith('.mcap') else 'sqlite3'
        return BagSummary(path=str(bag), storage=storage, messages=reader.message_count,
                          duration_s=reader.duration / 1e9 if reader.message_count else 0.0,
                          start_ns=reader.start_time, topics=topics,
                          custom_data=custom_data(bag))


def count_with_mcap(bag: Path) -> Counter:
    """Message counts per topic read by the independent `mcap` reader (a cross-check of rosbags)."""
    from mcap.reader import make_reader
    counts: Counter = Counter()
    with open(mcap_file(bag), 'rb') as fh:
        for _schema, channel, _message in make_reader(fh).iter_messages():
            counts[channel.topic] += 1
    return counts


@dataclass
class StatusSpan:
    """The recipe's statuses in a bag: reception times (log time) and the executive's header stamps."""

    recipe_id: str
    log_ns: list[int] = field(default_factory=list)
    stamp_ns: list[int] = field(default_factory=list)
    terminal: bool = False


def status_span(bag: Path, typestore=None) -> StatusSpan | None:
    """The statuses of the bag's recipe (custom_data's recipe id, else the most frequent one); None without any."""
    typestore = typestore or build_typestore(paths.interface_dirs())
    per_id: dict[str, StatusSpan] = {}
    with Reader(bag) as reader:
        wanted = custom_data(bag).get(META_RECIPE_ID, '')
        conns = [c for c in reader.connections if c.topic == STATUS_TOPIC]
        for conn, log_ns, raw in reader.messages(connections=conns):
            msg = typestore.deserialize_cdr(raw, conn.msgtype)
            if not msg.recipe_id:
                continue
            span = per_id.setdefault(msg.recipe_id, StatusSpan(msg.recipe_id))
            span.log_ns.append(log_ns)
            span.stamp_ns.append(msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec)
            span.terminal = span.terminal or msg.state in TERMINAL_STATES
    if not per_id:
        return None
    return per_id.get(wanted) or max(per_id.values(), key=lambda s: len(s.log_ns))


@dataclass
class Check:
    """One verdict of `bakebot-bag-info --check`."""

    name: str
    ok: bool
    detail: str


def check_bag(bag: Path, typestore=None) -> list[Check]:
    """Is the bag honest? Counts of both readers, offered QoS, Duration against the span of the recipe's statuses."""
    summary = summarize(bag)
    mcap_counts = count_with_mcap(bag)
    checks = []
    differ = {t: (e['count'], mcap_counts.get(t, 0)) for t, e in summary.topics.items()
              if e['count'] != mcap_counts.get(t, 0)}
    checks.append(Check('rosbags and mcap count the same messages', not differ,
                        f'{summary.messages} messages' if not differ else f'differ (rosbags, mcap): {differ}'))
    no_qos = sorted(t for t, e in summary.topics.items() if not e['durability'])
    not_latched = sorted(t for t in LATCHED_TOPICS if t in summary.topics
                         and QosDurability.TRANSIENT_LOCAL.name.lower() not in summary.topics[t]['durability'])
    checks.append(Check('every topic has its offered QoS, latched ones transient_local', not no_qos and not not_latched,
                        'ok' if not (no_qos or not_latched) else
                        f'no offered_qos_profiles: {no_qos}; not transient_local: {not_latched}'))
    checks.append(_duration_check(bag, summary, typestore))
    return checks


def _duration_check(bag: Path, summary: BagSummary, typestore) -> Check:
    name = 'Duration agrees with the span of the recipe\'s statuses'
    span = status_span(bag, typestore)
    if span is None:
        return Check(name, True, f'no {STATUS_TOPIC} with a recipe id: not an execution bag, nothing to compare')
    custom = summary.custom_data
    preroll = float(custom.get(META_PREROLL_S, DEFAULT_PREROLL_S))
    linger = float(custom.get(META_LINGER_S, DEFAULT_LINGER_S))
    start, end = summary.start_ns, summary.start_ns + int(summary.duration_s * 1e9)
    status_s = (span.log_ns[-1] - span.log_ns[0]) / 1e9
    before = (span.log_ns[0] - start) / 1e9
    after = (end - span.log_ns[-1]) / 1e9
    problems = []
    if before > preroll + SLACK_S:
        problems.append(f'starts {before:.1f} s before the first status (pre-roll is {preroll:.1f} s)')
    if span.terminal and after > linger + SLACK_S:
        problems.append(f'ends {after:.1f} s after the last status (linger is {linger:.1f} s)')
    drift = [log - stamp for log, stamp in zip(span.log_ns, span.stamp_ns) if stamp]
    if drift and (max(drift) - min(drift)) / 1e9 > STAMP_SPREAD_S:
        problems.append(f'reception times drift {(max(drift) - min(drift)) / 1e9:.1f} s from the status stamps')
    detail = (f'Duration {summary.duration_s:.1f} s, statuses of {span.recipe_id} span {status_s:.1f} s '
              f'({len(span.log_ns)} statuses, {before:.1f} s before, {after:.1f} s after'
              f'{"" if span.terminal else ", no terminal status"})')
    return Check(name, not problems, detail + ('; ' + '; '.join(problems) if problems else ''))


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
        qos = parse_qos(channel.metadata.get('offered_qos_profiles', ''))
        try:
            conns[cid] = writer.add_connection(channel.topic, msgtype, typestore=typestore, offered_qos_profiles=qos)
        except Exception:  # noqa: BLE001 - a type we do not know: keep its own definition
            conns[cid] = writer.add_connection(channel.topic, msgtype,
                                               msgdef=schema.data.decode() if schema else '',
                                               rihs01='', offered_qos_profiles=qos)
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
    """Entry point of `bakebot-bag-info`; with --check, exit 1 when a check fails."""
    parser = argparse.ArgumentParser(prog='bakebot-bag-info', description='Summarize a rosbag2 bag.')
    parser.add_argument('bag', type=Path)
    parser.add_argument('--json', action='store_true')
    parser.add_argument('--check', action='store_true',
                        help='cross-check: counts with the independent mcap reader, offered QoS, Duration against '
                             'the span of the recipe\'s statuses; exit 1 when one fails')
    opts = parser.parse_args(argv)
    try:
        summary = summarize(opts.bag)
        checks = check_bag(opts.bag) if opts.check else []
    except Exception as exc:  # noqa: BLE001 - report any unreadable bag plainly
        print(f'bakebot-bag-info: cannot read {opts.bag}: {exc} (try bakebot-bag-reindex)', file=sys.stderr)
        return 1
    data = summary.to_dict()
    if opts.check:
        data['mcap_counts'] = dict(count_with_mcap(opts.bag))
        data['checks'] = [c.__dict__ for c in checks]
    code = 0 if all(c.ok for c in checks) else 1
    if opts.json:
        print(json.dumps(data))
        return code
    print(f'Bag:        {summary.path}\nStorage:    {summary.storage}\nDuration:   {summary.duration_s:.3f} s\n'
          f'Messages:   {summary.messages}\nTopics:')
    for topic, entry in sorted(summary.topics.items()):
        extra = f'  (mcap: {data["mcap_counts"].get(topic, 0)})' if opts.check else ''
        qos = ','.join(sorted(set(entry['durability']))) or 'no QoS'
        print(f'  {topic:32s} {entry["type"]:45s} {entry["count"]:8d}  {qos}{extra}')
    for check in checks:
        print(f'Check:      [{"ok" if check.ok else "FAIL"}] {check.name}: {check.detail}')
    return code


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
