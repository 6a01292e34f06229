"""The recorder node: one MCAP bag per execution, readable by rosbags and mcap, also after SIGINT and SIGKILL."""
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
    assert processes.stop(rec, signal.SIGINT) == 0, processes.log('recorder')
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
