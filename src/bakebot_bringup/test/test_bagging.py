"""Bags: one MCAP bag per execution, readable by rosbags and mcap, recoverable after SIGKILL."""
import json
import subprocess
import sys
import textwrap
import time

import pytest
import yaml
from rosbags.rosbag2 import Reader

from bakebot_bringup import paths
from bakebot_bringup.bag_tools import check_bag, count_with_mcap, info_main, reindex, status_span, summarize
from bakebot_bringup.bagging import (META_LINGER_S, META_PREROLL_S, META_RECIPE_ID, BufferedMessage,
                                     ExecutionSegmenter, McapBag, build_typestore, offered_qos, safe_bag_name)


@pytest.fixture(scope='module')
def typestore():
    return build_typestore(paths.interface_dirs())


def _status_bytes(typestore, recipe_id, state):
    msgtype = 'bakebot_interfaces/msg/ExecutionStatus'
    cls = typestore.types[msgtype]
    header = typestore.types['std_msgs/msg/Header'](
        stamp=typestore.types['builtin_interfaces/msg/Time'](sec=0, nanosec=0), frame_id='')
    msg = cls(header=header, recipe_id=recipe_id, state=state, step_index=0, step_total=0, sentence='',
              primitive='', parameters=[], message='', bag_path='')
    return bytes(typestore.serialize_cdr(msg, msgtype))


def test_typestore_knows_the_project_interfaces(typestore):
    assert 'bakebot_interfaces/msg/ParsedRecipe' in typestore.types
    assert 'bakebot_interfaces/msg/ExecutionStatus' in typestore.types


def test_bag_round_trip_with_both_readers(tmp_path, typestore):
    bag = McapBag(tmp_path / 'run1', typestore)
    for i in range(20):
        bag.write(BufferedMessage('/bakebot/status', 'bakebot_interfaces/msg/ExecutionStatus', 1000 + i,
                                  _status_bytes(typestore, 'run1', 'running')))
    bag.close()
    summary = summarize(tmp_path / 'run1')
    assert summary.storage == 'mcap'
    assert summary.topics['/bakebot/status']['count'] == 20
    assert count_with_mcap(tmp_path / 'run1')['/bakebot/status'] == 20
    with Reader(tmp_path / 'run1') as reader:
        conn, _, raw = next(reader.messages())
        assert typestore.deserialize_cdr(raw, conn.msgtype).recipe_id == 'run1'


def test_segmenter_opens_a_bag_per_recipe_and_keeps_the_preroll():
    seg = ExecutionSegmenter(preroll_s=1.0)
    seg.buffer(BufferedMessage('/recipe/text', 'std_msgs/msg/String', 0, b'old'))
    seg.buffer(BufferedMessage('/recipe/text', 'std_msgs/msg/String', int(2e9), b'text'))
    assert seg.on_status('a', 'parsing') == ('a', None)
    assert [m.data for m in seg.drain_preroll()] == [b'text']
    assert seg.on_status('a', 'running') == (None, None)
    assert seg.on_status('b', 'running') == ('b', 'a')
    assert seg.on_status('c', 'error') == ('c', 'b')
    assert seg.on_status('', 'idle') == (None, None)


def test_safe_bag_name_has_no_path_separators():
    assert safe_bag_name('../../etc/passwd') == 'etc_passwd'
    assert safe_bag_name('') == 'recipe'
    assert '/' not in safe_bag_name('a/b')


def test_a_sigkilled_writer_is_recovered_by_reindex(tmp_path):
    """The writer flushes every 0.2 s; after SIGKILL reindex keeps every message up to the last flush (counted
    by the writer itself: a share of the messages written failed on a loaded machine, where the unflushed tail
    is a larger part of a 2 s run)."""
    bag_dir = tmp_path / 'killed'
    writer = textwrap.dedent(f"""
        import sys, time
        sys.path[:0] = {sys.path!r}
        from pathlib import Path
        from bakebot_bringup import paths
        from bakebot_bringup.bagging import BufferedMessage, McapBag, build_typestore
        ts = build_typestore(paths.interface_dirs())
        cls = ts.types['std_msgs/msg/String']
        bag = McapBag(Path({str(bag_dir)!r}), ts, flush_period_s=0.2)
        i = 0
        while True:
            data = bytes(ts.serialize_cdr(cls(data=f'msg {{i}}'), 'std_msgs/msg/String'))
            bag.write(BufferedMessage('/recipe/text', 'std_msgs/msg/String', 1_000_000 + i, data))
            i += 1
            print(i, bag.flushed_messages, flush=True)
            time.sleep(0.002)
    """)
    proc = subprocess.Popen([sys.executable, '-c', writer], stdout=subprocess.PIPE, text=True)
    first = proc.stdout.readline()   # the writer is up and writing (its imports can take seconds under load)
    assert first.strip(), 'the writer printed nothing'
    time.sleep(1.5)
    proc.kill()
    out, _ = proc.communicate()
    lines = [ln.split() for ln in (first + out).splitlines() if len(ln.split()) == 2]
    written, flushed = int(lines[-1][0]), int(lines[-1][1])
    assert flushed > 0, 'no flush in 1.5 s of writing'
    assert not (bag_dir / 'metadata.yaml').exists()
    with pytest.raises(Exception):
        summarize(bag_dir)
    result = reindex(bag_dir)
    assert flushed <= result['messages_recovered'] <= written + 1
    summary = summarize(bag_dir)
    assert summary.topics['/recipe/text']['count'] == result['messages_recovered']
    assert count_with_mcap(bag_dir)['/recipe/text'] == result['messages_recovered']
    json.dumps(result)


def _string_bytes(typestore, text):
    return bytes(typestore.serialize_cdr(typestore.types['std_msgs/msg/String'](data=text), 'std_msgs/msg/String'))


def _status_at(typestore, recipe_id, state, t_ns):
    """A serialized ExecutionStatus whose header stamp is its (simulated) publication time."""
    msgtype = 'bakebot_interfaces/msg/ExecutionStatus'
    T = typestore.types
    header = T['std_msgs/msg/Header'](stamp=T['builtin_interfaces/msg/Time'](sec=t_ns // 10**9,
                                                                             nanosec=t_ns % 10**9), frame_id='')
    msg = T[msgtype](header=header, recipe_id=recipe_id, state=state, step_index=0, step_total=0, sentence='',
                     primitive='', parameters=[], message='', bag_path='')
    return BufferedMessage('/bakebot/status', msgtype, t_ns + 2_000_000, bytes(typestore.serialize_cdr(msg, msgtype)))


LATCHED_QOS = offered_qos(history=1, depth=1, reliability=1, durability=1)
VOLATILE_QOS = offered_qos(history=1, depth=500, reliability=1, durability=2)


def _execution_bag(path, typestore, urdf_at_s, qos=True):
    """A 48 s execution (statuses at 1000 s and 1048 s) with the latched URDF stamped at `urdf_at_s`."""
    s = 10**9
    bag = McapBag(path, typestore, custom_data={META_RECIPE_ID: 'r1', META_PREROLL_S: '3.0', META_LINGER_S: '1.0'})
    bag.write(BufferedMessage('/robot_description', 'std_msgs/msg/String', int(urdf_at_s * s),
                              _string_bytes(typestore, '<robot/>')), [LATCHED_QOS] if qos else None)
    bag.write(_status_at(typestore, 'r1', 'running', 1000 * s), [VOLATILE_QOS] if qos else None)
    bag.write(_status_at(typestore, 'r1', 'done', 1048 * s))
    bag.write(BufferedMessage('/recipe/text', 'std_msgs/msg/String', int(1048.9 * s), _string_bytes(typestore, 'x')),
              [VOLATILE_QOS] if qos else None)
    bag.close()
    return path


def _verdicts(bag, typestore):
    return {c.name.split()[0] + ' ' + c.name.split()[1]: c for c in check_bag(bag, typestore)}


def test_check_passes_an_honest_execution_bag(tmp_path, typestore):
    bag = _execution_bag(tmp_path / 'honest', typestore, urdf_at_s=1000.0)
    checks = check_bag(bag, typestore)
    assert all(c.ok for c in checks), checks
    assert summarize(bag).duration_s == pytest.approx(48.9, abs=0.01)
    assert info_main([str(bag), '--check']) == 0


def test_check_fails_a_bag_stretched_by_an_old_latched_message(tmp_path, typestore, capsys):
    """The bug of the 48 s recipe whose bag said 507 s: the URDF kept the recorder's start-up time."""
    bag = _execution_bag(tmp_path / 'stretched', typestore, urdf_at_s=1000.0 - 459.0)
    verdict = _verdicts(bag, typestore)['Duration agrees']
    assert not verdict.ok and 'starts 459.0 s before the first status' in verdict.detail
    assert info_main([str(bag), '--check']) == 1
    assert 'FAIL' in capsys.readouterr().out


def test_check_fails_a_bag_without_offered_qos(tmp_path, typestore):
    bag = _execution_bag(tmp_path / 'noqos', typestore, urdf_at_s=1000.0, qos=False)
    verdict = _verdicts(bag, typestore)['every topic']
    assert not verdict.ok and '/robot_description' in verdict.detail


def test_offered_qos_reaches_metadata_yaml_and_survives_reindex(tmp_path, typestore):
    bag = _execution_bag(tmp_path / 'qos', typestore, urdf_at_s=1000.0)
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    topics = {t['topic_metadata']['name']: t['topic_metadata'] for t in meta['topics_with_message_count']}
    assert topics['/robot_description']['offered_qos_profiles'][0]['durability'] == 'transient_local'
    assert topics['/bakebot/status']['offered_qos_profiles'][0]['durability'] == 'volatile'
    assert meta['custom_data'][META_RECIPE_ID] == 'r1'
    (bag / 'metadata.yaml').unlink()   # as after a SIGKILL
    reindex(bag)
    assert summarize(bag).topics['/robot_description']['durability'] == ['transient_local']


def test_status_span_is_the_recipes_statuses(tmp_path, typestore):
    span = status_span(_execution_bag(tmp_path / 'span', typestore, urdf_at_s=1000.0), typestore)
    assert span.recipe_id == 'r1' and span.terminal
    assert (span.log_ns[-1] - span.log_ns[0]) == 48 * 10**9
