"""The real pr2_sim_bridge node as a subprocess: topics, services, action with feedback and cancel."""
import time

import pytest
from graph_testing import free_domain_id

rclpy = pytest.importorskip('rclpy')
from rclpy.action import ActionClient  # noqa: E402
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402

from action_msgs.msg import GoalStatus  # noqa: E402
from bakebot_interfaces.action import RunPrimitive  # noqa: E402
from bakebot_interfaces.msg import ActionParameter  # noqa: E402
from bakebot_interfaces.srv import WorldState  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from std_msgs.msg import String  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402

from bridge_testing import probe_and_bridge, start_bridge  # noqa: E402

DOMAIN = str(free_domain_id())   # leased for this process (graph_testing)


def _wait(fn, timeout, what):
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end:
        if fn():
            return
        time.sleep(0.05)
    raise AssertionError(f'timed out waiting for {what}')


@pytest.fixture(scope='module')
def bridge(tmp_path_factory):
    proc = start_bridge(DOMAIN, tmp_path_factory.mktemp('bridge') / 'world.json')   # a fresh kitchen
    with probe_and_bridge(DOMAIN, proc, 'pr2_sim_bridge_probe') as node:
        yield node, proc


def _call(node, srv_type, name, req, timeout=20.0):
    cli = node.create_client(srv_type, name)
    assert cli.wait_for_service(timeout_sec=timeout), f'{name} not available'
    fut = cli.call_async(req)
    _wait(fut.done, timeout, name)
    return fut.result()


@pytest.mark.integration   # starts the node process (DDS)
def test_joint_states_every_joint_at_50hz(bridge):
    node, _ = bridge
    stamps, names = [], []

    def cb(msg):
        stamps.append(msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9)
        names.append(set(msg.name))
    node.create_subscription(JointState, '/joint_states', cb, 50)
    _wait(lambda: len(stamps) >= 60, 60.0, '/joint_states')
    rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
    assert rate >= 45.0, rate       # 50 Hz nominal (publisher stamps; the machine is shared)
    assert {'torso_lift_joint', 'r_wrist_roll_joint', 'l_shoulder_pan_joint', 'head_tilt_joint'} <= names[-1]
    assert len(names[-1]) == 30


@pytest.mark.integration   # starts the node process (DDS)
def test_robot_description_is_latched(bridge):
    node, _ = bridge
    got = []
    qos = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)
    node.create_subscription(String, '/robot_description', lambda m: got.append(m.data), qos)
    _wait(lambda: got, 20.0, '/robot_description')
    assert '<robot' in got[0] and 'r_gripper_tool_frame' in got[0] and 'package://' not in got[0]


@pytest.mark.integration   # starts the node process (DDS)
def test_world_state_and_reset(bridge):
    node, _ = bridge
    res = _call(node, WorldState, '/pr2/world_state', WorldState.Request())
    assert res.ok and res.base_location == 'table'
    assert {'mixing_bowl', 'cookie_sheet', 'oven'} <= {o.name for o in res.objects}
    assert res.oven_door_angle_rad == pytest.approx(0.0, abs=0.01) and '"oven"' in res.debug_json
    res = _call(node, Trigger, '/pr2/reset', Trigger.Request())
    assert res.success, res.message


def _goal(primitive, target='', destination='', **params):
    g = RunPrimitive.Goal()
    g.primitive, g.target, g.destination = primitive, target, destination
    for k, v in params.items():
        p = ActionParameter(name=k, value=str(v))
        if isinstance(v, (int, float)):
            p.has_numeric, p.numeric_value = True, float(v)
        g.parameters.append(p)
    return g


def _run(client, goal, feedback=None, timeout=120.0):
    fut = client.send_goal_async(goal, feedback_callback=feedback)
    _wait(fut.done, 20.0, 'goal acceptance')
    handle = fut.result()
    assert handle.accepted
    res = handle.get_result_async()
    _wait(res.done, timeout, f'result of {goal.primitive}')
    return handle, res.result()


@pytest.fixture(scope='module')
def primitive_client(bridge):
    """One action client for the module's tests, answered once before they start (a fresh clone's run lost
    the first goal response of a client made later on the same node)."""
    node, _ = bridge
    client = ActionClient(node, RunPrimitive, '/pr2/run_primitive')
    assert client.wait_for_server(timeout_sec=20.0)
    # wait_for_server sees the server's endpoints, not the server seeing ours: under load the answer to
    # a first goal can still be lost. Send an unsupported goal (it moves nothing) until one is answered.
    for _ in range(6):
        fut = client.send_goal_async(_goal('juggle', 'warm-up'))
        t_end = time.monotonic() + 5.0
        while not fut.done() and time.monotonic() < t_end:
            time.sleep(0.05)
        if fut.done():
            res = fut.result().get_result_async()
            _wait(res.done, 20.0, 'the warm-up goal result')
            break
    else:
        raise AssertionError('no goal response from the bridge in 6 tries')
    yield client
    client.destroy()


@pytest.mark.integration   # starts the node process (DDS)
def test_run_primitive_feedback_failure_and_cancel(bridge, primitive_client):
    node, _ = bridge
    client = primitive_client
    _, res = _run(client, _goal('juggle', 'egg'))
    assert res.result.outcome == RunPrimitive.Result.UNSUPPORTED
    assert res.result.failure_reason == "unsupported primitive 'juggle'"
    fb = []
    _, res = _run(client, _goal('preheat', 'oven', temperature_c=180.0), feedback=lambda m: fb.append(m.feedback))
    assert res.status == GoalStatus.STATUS_SUCCEEDED and res.result.outcome == RunPrimitive.Result.SUCCEEDED, \
        res.result.failure_reason
    assert [f.motion for f in fb] == ['set_thermostat', 'wait_preheat'] and fb[-1].motion_total == 2
    ws = _call(node, WorldState, '/pr2/world_state', WorldState.Request())
    assert ws.oven_setpoint_c == 180.0 and ws.oven_temperature_c > 170.0
    _, res = _run(client, _goal('mise_en_place', ingredient='butter'))
    assert res.result.outcome == RunPrimitive.Result.SUCCEEDED, res.result.failure_reason
    # cancel a pour after its first motion step
    fb = []
    fut = client.send_goal_async(_goal('pour', 'butter', 'mixing_bowl'), feedback_callback=lambda m: fb.append(m))
    _wait(fut.done, 20.0, 'pour accepted')
    handle = fut.result()
    _wait(lambda: len(fb) >= 2, 60.0, 'pour feedback')
    handle.cancel_goal_async()
    res = handle.get_result_async()
    _wait(res.done, 60.0, 'canceled pour')
    assert res.result().status == GoalStatus.STATUS_CANCELED
    assert res.result().result.failure_reason == 'canceled'
    assert res.result().result.outcome == RunPrimitive.Result.CANCELED
    ws = _call(node, WorldState, '/pr2/world_state', WorldState.Request())
    butter = [o for o in ws.objects if o.name == 'butter'][0]
    assert butter.particle_count > 0 and not butter.holder.endswith('gripper')


def test_params_to_dict_collects_repeated_ingredients():
    from pr2_sim_bridge.node import params_to_dict
    d = params_to_dict([ActionParameter(name='ingredient', value='butter'),
                        ActionParameter(name='ingredient', value='brown sugar'),
                        ActionParameter(name='repetitions', value='3', has_numeric=True, numeric_value=3.0)])
    assert d == {'ingredients': ['butter', 'brown sugar'], 'repetitions': 3.0}


@pytest.mark.integration   # starts the node process (DDS)
def test_diagnostics_count_goals_and_carry_the_real_time_factor(bridge, primitive_client):
    from diagnostic_msgs.msg import DiagnosticArray
    node, _ = bridge
    got = []
    node.create_subscription(DiagnosticArray, '/diagnostics', lambda m: got.extend(
        (time.monotonic(), {kv.key: kv.value for kv in s.values}) for s in m.status
        if s.name == 'pr2_sim_bridge: primitives'), 10)
    _wait(lambda: got, 20.0, 'a first /diagnostics from the bridge')
    before = got[-1][1]
    client = primitive_client
    _, res = _run(client, _goal('juggle', 'egg'))
    assert res.result.outcome == RunPrimitive.Result.UNSUPPORTED
    for goal in (_goal('mise_en_place', ingredient='sugar'), _goal('pour', 'sugar', 'mixing_bowl')):
        _, res = _run(client, goal)
        assert res.result.outcome == RunPrimitive.Result.SUCCEEDED, res.result.failure_reason
    t = time.monotonic()
    _wait(lambda: got[-1][0] > t + 0.1, 5.0, '/diagnostics after the goals')
    after = got[-1][1]
    assert {'goals_received', 'goals_done', 'goals_refused', 'goals_failed', 'last_error', 'rtf_window',
            'rtf_motion', 'sim_time_s'} <= set(after)
    assert int(after['goals_received']) - int(before['goals_received']) == 3
    assert int(after['goals_done']) - int(before['goals_done']) == 2
    assert int(after['goals_failed']) - int(before['goals_failed']) == 1
    assert after['last_error'].startswith('juggle unsupported')
    assert float(after['rtf_motion']) > 0 and float(after['rtf_window_s']) > 0
    gaps = [b[0] - a[0] for a, b in zip(got, got[1:])]
    assert 0.5 < sorted(gaps)[len(gaps) // 2] < 2.0, gaps      # 1 Hz
