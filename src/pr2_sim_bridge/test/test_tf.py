"""/tf and /tf_static of the real bridge node: composed from odom to every link they equal Pinocchio FK."""
import json
import time
from pathlib import Path

import numpy as np
import pytest
from graph_testing import free_domain_id

rclpy = pytest.importorskip('rclpy')
pin = pytest.importorskip('pinocchio')
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from tf2_msgs.msg import TFMessage  # noqa: E402

from bakebot_interfaces.srv import WorldState  # noqa: E402
from pr2_sim_bridge.tf_frames import FrameTree, Transform, compose, frame_id, optical_frame  # noqa: E402
from pr2_sim_bridge.world import find_pr2_urdf  # noqa: E402

from bridge_testing import probe_and_bridge, start_bridge  # noqa: E402

DOMAIN = str(free_domain_id())   # leased for this process (graph_testing)
ROOT = Path(__file__).resolve().parents[3]
# RIHS01 hash of tf2_msgs/msg/TFMessage in ROS 2 Jazzy: what RViz, Foxglove and tf2_ros match on
JAZZY_TFMESSAGE_HASH = 'RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087'


def _wait(fn, timeout, what):
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end:
        if fn():
            return
        time.sleep(0.05)
    raise AssertionError(f'timed out waiting for {what}')


def _from_msg(msg):
    out = []
    for t in msg.transforms:
        tr, r = t.transform.translation, t.transform.rotation
        out.append(Transform(t.header.frame_id, t.child_frame_id, (tr.x, tr.y, tr.z), (r.x, r.y, r.z, r.w)))
    return out


def _fk(model, data, names, positions, link):
    """The test's own Pinocchio FK of one link in base_footprint."""
    q = pin.neutral(model)
    for n, v in zip(names, positions):
        j = model.joints[model.getJointId(n)]
        if j.nq == 2:
            q[j.idx_q], q[j.idx_q + 1] = np.cos(v), np.sin(v)
        else:
            q[j.idx_q] = v
    pin.framesForwardKinematics(model, data, q)
    return data.oMf[model.getFrameId(link, pin.FrameType.BODY)]


def test_tfmessage_is_the_ros2_definition():
    assert TFMessage.get_fields_and_field_types() == {'transforms': 'sequence<geometry_msgs/TransformStamped>'}
    share = ROOT / 'ros2_ws' / 'install' / 'tf2_msgs' / 'share' / 'tf2_msgs' / 'msg' / 'TFMessage.json'
    if share.is_file():   # the workspace's own build (a full ROS install uses its own, same hash)
        hashes = json.loads(share.read_text())['type_hashes']
        assert hashes[0] == {'type_name': 'tf2_msgs/msg/TFMessage', 'hash_string': JAZZY_TFMESSAGE_HASH}


def test_frame_tree_covers_every_link_once():
    tree = FrameTree(find_pr2_urdf())
    static = tree.static_transforms()
    moving = tree.moving_transforms(['torso_lift_joint', 'r_wrist_roll_joint'], [0.2, 4.0])
    children = [t.child for t in static + moving]
    assert len(children) == len(set(children)) == len(tree.links) - 1
    assert tree.root_link == 'base_footprint' and tree.root_link not in children
    with pytest.raises(ValueError, match='not in'):
        tree.moving_transforms(['no_such_joint'], [0.0])
    assert frame_id('brown sugar') == 'brown_sugar'
    # optical frame on a link looking along x: columns x right (-y), y down (-z), z forward (+x)
    R = compose([optical_frame('head', 'cam', (0, 0, 0))], 'cam', 'head')[:3, :3]
    assert np.allclose(R, [[0, 0, 1], [-1, 0, 0], [0, -1, 0]])


@pytest.mark.integration   # starts the node process (DDS)
def test_tf_composed_from_odom_matches_pinocchio_fk(tmp_path):
    proc = start_bridge(DOMAIN, tmp_path / 'world.json')
    with probe_and_bridge(DOMAIN, proc, 'tf_probe') as node:
        tf, static, js = [], [], {}
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)
        node.create_subscription(TFMessage, '/tf', tf.append, 100)
        node.create_subscription(TFMessage, '/tf_static', static.append, latched)
        node.create_subscription(JointState, '/joint_states',
                                 lambda m: js.__setitem__((m.header.stamp.sec, m.header.stamp.nanosec), m), 100)
        _wait(lambda: static and len(tf) >= 60, 90.0, '/tf and /tf_static')
        stamps = [(m.transforms[0].header.stamp.sec, m.transforms[0].header.stamp.nanosec) for m in tf]
        t = [s + ns * 1e-9 for s, ns in stamps]
        assert (len(t) - 1) / (t[-1] - t[0]) >= 45.0            # at the /joint_states rate (50 Hz)
        msg = next(m for m, s in zip(reversed(tf), reversed(stamps)) if s in js)   # same stamp as a joint state
        joints = js[(msg.transforms[0].header.stamp.sec, msg.transforms[0].header.stamp.nanosec)]
        transforms = _from_msg(static[-1]) + _from_msg(msg)
        model = pin.buildModelFromUrdf(str(find_pr2_urdf()))
        data = model.createData()
        cli = node.create_client(WorldState, '/pr2/world_state')
        assert cli.wait_for_service(timeout_sec=20.0)
        fut = cli.call_async(WorldState.Request())
        _wait(fut.done, 20.0, '/pr2/world_state')
        ws = fut.result()
        bx, by = json.loads(ws.debug_json)['base_xy']
        links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
        assert len(links) == 82
        worst = 0.0
        for link in links:
            T = compose(transforms, link, 'odom')
            M = _fk(model, data, joints.name, joints.position, link)
            worst = max(worst, float(np.abs(T[:3, 3] - (M.translation + [bx, by, 0.0])).max()))
            assert np.allclose(T[:3, :3], M.rotation, atol=1e-9), link     # base yaw is 0 at the table
        print(f'largest tf vs FK error over {len(links)} links: {worst:.2e} m')
        assert worst < 1e-6
        bowl = next(o for o in ws.objects if o.name == 'mixing_bowl')
        T = compose(transforms, 'mixing_bowl', 'odom')
        assert np.allclose(T[:3, 3], [bowl.pose.position.x, bowl.pose.position.y, bowl.pose.position.z], atol=1e-4)
        compose(transforms, 'oven_door', 'odom')      # the door hangs on the oven, the oven on odom
        compose(transforms, 'table', 'odom')
        compose(transforms, 'head_camera_optical_frame', 'odom')   # the frame of the camera images
