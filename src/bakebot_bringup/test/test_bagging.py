"""Bags: one MCAP bag per execution, readable by rosbags and mcap, recoverable after SIGKILL."""
import json
import subprocess
import sys
import textwrap
import time

import pytest
from rosbags.rosbag2 import Reader

from bakebot_bringup import paths
from bakebot_bringup.bag_tools import count_with_mcap, reindex, summarize
from bakebot_bringup.bagging import (BufferedMessage, ExecutionSegmenter, McapBag, build_typestore,
                                     safe_bag_name)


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
    """The writer flushes every 0.2 s; after SIGKILL reindex keeps all but the last unflushed period."""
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
            print(i, flush=True)
            time.sleep(0.002)
    """)
    proc = subprocess.Popen([sys.executable, '-c', writer], stdout=subprocess.PIPE, text=True)
    time.sleep(2.0)
    proc.kill()
    out, _ = proc.communicate()
    written = int(out.split()[-1])
    assert not (bag_dir / 'metadata.yaml').exists()
    with pytest.raises(Exception):
        summarize(bag_dir)
    result = reindex(bag_dir)
    assert result['messages_recovered'] >= written * 0.6
    summary = summarize(bag_dir)
    assert summary.topics['/recipe/text']['count'] == result['messages_recovered']
    assert count_with_mcap(bag_dir)['/recipe/text'] == result['messages_recovered']
    json.dumps(result)
