"""The recorder node: one MCAP bag per execution, readable by rosbags and mcap, also after SIGINT and SIGKILL."""
import os
import signal
import time

import pytest
from graph_testing import PYTHON, wait_until

pytestmark = pytest.mark.integration


def _publishers(node):
    from bakebot_interfaces.msg import ExecutionStatus
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String
    qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
    return (node.create_publisher(ExecutionStatus, '/bakebot/status', qos),
            node.create_publisher(JointState, '/joint_states', qos),
            node.create_publisher(String, '/recipe/text', qos))


def _status(recipe_id, state):
    from bakebot_interfaces.msg import ExecutionStatus
    return ExecutionStatus(recipe_id=recipe_id, state=state)


def _stop_twice(proc, gap_s: float = 0.05) -> int:
    """SIGINT to the process group, then again while it stops (what Ctrl-C under `ros2 launch` does)."""
    os.killpg(proc.pid, signal.SIGINT)
    time.sleep(gap_s)
    try:
        os.killpg(proc.pid, signal.SIGINT)
    except ProcessLookupError:
        pass
    return proc.wait(timeout=20)


def test_one_bag_per_execution_and_clean_close_on_sigint(tmp_path, processes, rclpy_context):
    import rclpy
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String
    from bakebot_bringup.bag_tools import count_with_mcap, summarize
    bag_dir = tmp_path / 'bags'
    rec = processes.start('recorder', [PYTHON, '-m', 'bakebot_bringup.recorder', '--ros-args',
                                       '-p', f'bag_dir:={bag_dir}', '-p', 'linger_s:=0.2'])
    node = rclpy.create_node('recorder_test', context=rclpy_context)
    status_pub, js_pub, text_pub = _publishers(node)
    wait_until(lambda: status_pub.get_subscription_count() and js_pub.get_subscription_count(), 30,
               'the recorder to subscribe')
    text_pub.publish(String(data='Add sugar.'))
    time.sleep(0.2)
    for recipe in ('first', 'second'):
        status_pub.publish(_status(recipe, 'running'))
        for i in range(30):
            js_pub.publish(JointState(name=['torso_lift_joint'], position=[0.01 * i]))
            time.sleep(0.005)
        status_pub.publish(_status(recipe, 'done'))
        time.sleep(0.6)
    # a third execution still open when the recorder is stopped with SIGINT
    status_pub.publish(_status('third', 'running'))
    for i in range(10):
        js_pub.publish(JointState(name=['torso_lift_joint'], position=[0.0]))
        time.sleep(0.005)
    time.sleep(0.5)
    assert _stop_twice(rec) == 0, processes.log('recorder')
    assert 'Traceback' not in processes.log('recorder')
    node.destroy_node()
    for recipe, n_js in (('first', 30), ('second', 30), ('third', 10)):
        summary = summarize(bag_dir / recipe)
        assert summary.topics['/joint_states']['count'] == n_js, (recipe, summary.topics)
        assert count_with_mcap(bag_dir / recipe)['/joint_states'] == n_js
    first = summarize(bag_dir / 'first')
    assert first.topics['/recipe/text']['count'] == 1  # the pre-roll put the recipe text in its bag
    assert first.topics['/bakebot/status']['count'] == 2
    assert '/recipe/text' not in summarize(bag_dir / 'second').topics  # drained into the first bag


def test_sigkilled_recorder_bag_is_recovered(tmp_path, processes, rclpy_context):
    import rclpy
    from sensor_msgs.msg import JointState
    from bakebot_bringup.bag_tools import reindex, summarize
    bag_dir = tmp_path / 'bags'
    rec = processes.start('recorder', [PYTHON, '-m', 'bakebot_bringup.recorder', '--ros-args',
                                       '-p', f'bag_dir:={bag_dir}', '-p', 'flush_period_s:=0.2'])
    node = rclpy.create_node('recorder_kill_test', context=rclpy_context)
    status_pub, js_pub, _ = _publishers(node)
    wait_until(lambda: status_pub.get_subscription_count() and js_pub.get_subscription_count(), 30,
               'the recorder to subscribe')
    status_pub.publish(_status('killed', 'running'))
    sent = 0
    t_end = time.monotonic() + 2.0
    while time.monotonic() < t_end:
        js_pub.publish(JointState(name=['torso_lift_joint'], position=[0.0]))
        sent += 1
        time.sleep(0.01)
    time.sleep(0.5)  # > flush period: everything sent is on disk
    processes.stop(rec, signal.SIGKILL)
    node.destroy_node()
    assert not (bag_dir / 'killed' / 'metadata.yaml').exists()
    result = reindex(bag_dir / 'killed')
    recovered = summarize(bag_dir / 'killed').topics['/joint_states']['count']
    assert recovered == sent, (recovered, sent, result)
    print(f'recorder SIGKILLed: {recovered} of {sent} /joint_states messages recovered by reindex '
          f'({result["complete_chunks"]} complete chunks)')


def test_latched_urdf_does_not_stretch_the_bag_and_the_bag_is_honest(tmp_path, processes, rclpy_context):
    """The URDF arrives 3 s before the execution (more than the pre-roll): the bag still spans the execution only,
    keeps the URDF's QoS for a replay, and `bakebot-bag-info --check` agrees; /diagnostics counts what came in."""
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String
    from bakebot_bringup.bag_tools import check_bag, custom_data, info_main, summarize
    from bakebot_bringup.bagging import META_LATCHED_PREFIX
    bag_dir = tmp_path / 'bags'
    rec = processes.start('recorder', [PYTHON, '-m', 'bakebot_bringup.recorder', '--ros-args',
                                       '-p', f'bag_dir:={bag_dir}', '-p', 'linger_s:=0.2', '-p', 'preroll_s:=1.0'])
    node = rclpy.create_node('recorder_latch_test', context=rclpy_context)
    status_pub, js_pub, _ = _publishers(node)
    urdf_pub = node.create_publisher(String, '/robot_description', QoSProfile(
        depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    diagnostics = []
    node.create_subscription(DiagnosticArray, '/diagnostics', diagnostics.append, 10)
    urdf_pub.publish(String(data='<robot name="pr2"/>'))
    wait_until(lambda: status_pub.get_subscription_count() and urdf_pub.get_subscription_count(), 30,
               'the recorder to subscribe')
    time.sleep(3.0)
    t0 = time.monotonic()
    status_pub.publish(_stamped(node, 'latched', 'running'))
    for i in range(20):
        js_pub.publish(JointState(name=['torso_lift_joint'], position=[0.01 * i]))
        time.sleep(0.025)
    status_pub.publish(_stamped(node, 'latched', 'done'))
    span_s = time.monotonic() - t0
    executor = rclpy.executors.SingleThreadedExecutor(context=rclpy_context)
    executor.add_node(node)

    def recorder_status():
        executor.spin_once(timeout_sec=0.1)
        found = [s for a in diagnostics for s in a.status if s.name == 'bakebot_recorder: bags']
        values = {kv.key: kv.value for kv in found[-1].values} if found else {}
        return values if values.get('bags_closed') == '1' else None

    values = wait_until(recorder_status, 15, 'the recorder to report a closed bag on /diagnostics')
    assert int(values['received']) >= 23 and values['lost_in_transport'] == '0' and values['write_errors'] == '0'
    assert _stop_twice(rec) == 0, processes.log('recorder')
    node.destroy_node()
    bag = bag_dir / 'latched'
    summary = summarize(bag)
    assert summary.topics['/robot_description']['count'] == 1
    assert summary.topics['/robot_description']['durability'] == ['transient_local']
    assert summary.duration_s < span_s + 0.2 + 1.0, summary   # the execution and the linger, not the 3 s before
    latched_ns = int(custom_data(bag)[META_LATCHED_PREFIX + '/robot_description'])
    assert summary.start_ns - latched_ns > 2.5e9            # the real reception time is kept, outside the bag
    checks = check_bag(bag)
    assert all(c.ok for c in checks), checks
    assert info_main([str(bag), '--check']) == 0


def _stamped(node, recipe_id, state):
    msg = _status(recipe_id, state)
    msg.header.stamp = node.get_clock().now().to_msg()
    return msg
