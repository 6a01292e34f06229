"""World continuity: a checkpoint rebuilds the same kitchen (core), and a SIGKILLed bridge node comes back with
it; /pr2/reset clears it; a double SIGINT stops the node cleanly."""
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pybullet as p
import pytest
from graph_testing import free_domain_id
from bakebot_config import find_config

from pr2_sim_bridge import checkpoint
from pr2_sim_bridge.primitives import Primitives
from pr2_sim_bridge.world import World

PARAMS = find_config('pr2_sim_bridge', 'pr2_sim_bridge.yaml')
DOMAIN = str(free_domain_id())   # leased for this process (graph_testing)


def _summary(state: dict) -> dict:
    """What the executive and the dish depend on: where things are, what is in them, the oven, the clock."""
    objs = {o['name']: (tuple(round(v, 5) for v in o['position']), o['content_counts'], o['holder'], o['state'])
            for o in state['objects']}
    oven = {k: (round(v, 6) if isinstance(v, float) else v) for k, v in state['oven'].items()}
    return {'objects': objs, 'oven': oven, 'sim_time_s': round(state['sim_time_s'], 6),
            'base': (state['base_location'], tuple(state['base_xy'])), 'held': state['held']}


def test_checkpoint_rebuilds_the_same_world(tmp_path):
    w = World()
    prims = Primitives(w)
    w2 = None
    try:
        r = prims.run('mise_en_place', '', '', {'ingredients': ['butter', 'sugar', 'apple'],
                                                'consistency_apple': 'solid'})
        assert r.success, r.failure_reason
        assert prims.run('pour', 'butter', 'mixing_bowl').success
        assert prims.run('cut', 'apple', '', {'pieces': 2}).outcome is not None    # cut or not: pieces are kept
        assert prims.run('preheat', 'oven', '', {'temperature_c': 175.0}).success
        path = tmp_path / 'ck' / 'world.json'
        checkpoint.save(path, checkpoint.capture(w, prims))
        assert not list(path.parent.glob('*.tmp'))                       # atomic: no half file left
        w2 = World()
        prims2 = Primitives(w2)
        checkpoint.restore(w2, checkpoint.load(path), prims2)
        before, after = _summary(w.state()), _summary(w2.state())
        assert after == before
        assert after['objects']['mixing_bowl'][1] == {'butter': 40}
        assert w2.objects['butter'].geometry.get('frozen')            # the emptied bowl stays still in the bin
        assert p.getDynamicsInfo(w2.objects['butter'].body, -1, physicsClientId=w2.client)[0] == 0.0
        assert prims2.initial_counts == prims.initial_counts
        w.pantry = [('raisins', 'powder')]               # a bowl waiting for a slot survives the restart too
        checkpoint.restore(w2, checkpoint.capture(w, prims), prims2)
        assert w2.pantry == [('raisins', 'powder')]
        w.pantry = []
        checkpoint.restore(w2, checkpoint.load(path), prims2)
        # the restored world works: the next pour brings the sugar to the butter
        assert prims2.run('pour', 'sugar', 'mixing_bowl').success
        assert w2.contents('mixing_bowl') == {'butter': 40, 'sugar': 40}
        # a damaged or foreign checkpoint is refused with a reason and leaves a fresh kitchen
        (tmp_path / 'bad.json').write_text('{"version": 1, "sim_time_s": 3')
        with pytest.raises(checkpoint.CheckpointError, match='not JSON'):
            checkpoint.load(tmp_path / 'bad.json')
        with pytest.raises(checkpoint.CheckpointError, match='version'):
            checkpoint.restore(w2, {'version': 99})
        data = checkpoint.capture(w, prims)
        data['particles'][0]['container'] = 'no_such_bowl'
        with pytest.raises(checkpoint.CheckpointError, match='no_such_bowl'):
            checkpoint.restore(w2, data)
        assert w2.sim_time == 0.0 and not w2.particles
    finally:
        w.close()
        if w2 is not None:
            w2.close()


def _start(ckpt: Path):
    env = dict(os.environ, ROS_DOMAIN_ID=DOMAIN, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', PYTHONUNBUFFERED='1')
    return subprocess.Popen([sys.executable, '-m', 'pr2_sim_bridge.node', '--ros-args', '--params-file', str(PARAMS),
                             '-p', f'checkpoint_path:={ckpt}', '-p', 'camera_rate_hz:=0.0'],
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)


def _wait(fn, timeout, what):
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end:
        if fn():
            return
        time.sleep(0.05)
    raise AssertionError(f'timed out waiting for {what}')


@pytest.mark.integration   # starts the node process (DDS)
def test_killed_bridge_node_restores_its_world_and_stops_cleanly(tmp_path):
    rclpy = pytest.importorskip('rclpy')
    from rclpy.action import ActionClient
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from std_srvs.srv import Trigger

    from bakebot_interfaces.action import RunPrimitive
    from bakebot_interfaces.msg import ActionParameter
    from bakebot_interfaces.srv import WorldState

    ckpt = tmp_path / 'world.json'
    proc = _start(ckpt)
    rclpy.init(domain_id=int(DOMAIN))
    node = Node('continuity_probe')
    ex = SingleThreadedExecutor()
    ex.add_node(node)
    stop = threading.Event()
    spin = threading.Thread(target=lambda: [ex.spin_once(timeout_sec=0.05) for _ in iter(stop.is_set, True)],
                            daemon=True)
    spin.start()

    def call(srv, name, req, timeout=90.0):
        # a request sent while DDS still matches the killed server is lost: ask again until answered
        t_end = time.monotonic() + timeout
        while time.monotonic() < t_end:
            cli = node.create_client(srv, name)
            try:
                if cli.wait_for_service(timeout_sec=5.0):
                    fut = cli.call_async(req)
                    t_try = time.monotonic() + 5.0
                    while not fut.done() and time.monotonic() < t_try:
                        time.sleep(0.05)
                    if fut.done():
                        return fut.result()
            finally:
                node.destroy_client(cli)
        raise AssertionError(f'no answer from {name}')

    def run(primitive, target='', **params):
        client = ActionClient(node, RunPrimitive, '/pr2/run_primitive')
        assert client.wait_for_server(timeout_sec=60.0)
        goal = RunPrimitive.Goal(primitive=primitive, target=target)
        for k, v in params.items():
            goal.parameters.append(ActionParameter(name=k, value=str(v), has_numeric=isinstance(v, float),
                                                   numeric_value=float(v) if isinstance(v, float) else 0.0))
        fut = client.send_goal_async(goal)
        _wait(fut.done, 30.0, 'goal accepted')
        res = fut.result().get_result_async()
        _wait(res.done, 120.0, primitive)
        client.destroy()
        return res.result().result

    def world():
        ws = call(WorldState, '/pr2/world_state', WorldState.Request())
        assert ws.ok, ws.error
        return _summary(json.loads(ws.debug_json))

    try:
        assert run('mise_en_place', ingredient='butter').outcome == RunPrimitive.Result.SUCCEEDED
        assert run('preheat', 'oven', temperature_c=160.0).outcome == RunPrimitive.Result.SUCCEEDED
        before = world()
        assert before['oven']['setpoint_c'] == 160.0 and ckpt.is_file()
        proc.kill()                                     # SIGKILL: nothing runs on the way out
        proc.wait(timeout=10)
        proc = _start(ckpt)                             # the respawn
        after = world()
        assert after == before
        assert after['objects']['butter'][1] == {'butter': 40}
        assert call(Trigger, '/pr2/reset', Trigger.Request()).success
        assert not ckpt.exists()                        # a reset kitchen is not restored later
        assert world()['oven']['setpoint_c'] == 0.0
        # Ctrl-C under `ros2 launch` arrives twice: no traceback, exit 0
        proc.send_signal(signal.SIGINT)
        time.sleep(0.3)
        proc.send_signal(signal.SIGINT)
        rc = proc.wait(timeout=30)
        out = proc.stdout.read().decode(errors='replace')
        assert rc == 0 and 'Traceback' not in out, out[-2000:]
    finally:
        stop.set()
        spin.join(timeout=2)
        node.destroy_node()
        rclpy.try_shutdown()
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=10)
