"""ROS 2 shell of the simulated PR2 (node ``pr2_sim_bridge``).

Wires the world core (``world``, ``motion``, ``perception``, ``primitives``) to:

* action ``/pr2/run_primitive`` (bakebot_interfaces/RunPrimitive): feedback per motion step, cancel;
* topic ``/joint_states`` (sensor_msgs/JointState) from a timer (``joint_state_rate_hz``, every PR2 joint);
* topic ``/robot_description`` (std_msgs/String, transient local: late subscribers get it);
* topics ``/tf`` and ``/tf_static`` (tf2_msgs/TFMessage): ``world_frame`` -> ``base_footprint`` -> every link
  (Pinocchio FK of the same URDF, with each /joint_states message; ``tf_robot_links: false`` leaves the links
  to robot_state_publisher) and the kitchen objects (``tf_frames``);
* service ``/pr2/world_state`` (bakebot_interfaces/WorldState) and ``/pr2/reset`` (std_srvs/Trigger);
* world continuity: after every completed primitive the world is checkpointed atomically to
  ``checkpoint_path`` (default ``<ROS log dir>/pr2_sim_bridge/world_domain<ROS_DOMAIN_ID>.json``); a respawned
  bridge restores it, ``/pr2/reset`` clears it (``checkpoint``);
* ``/diagnostics`` (diagnostic_msgs/DiagnosticArray) every ``diagnostics_period_s``: goals received, done,
  refused, failed and canceled, the last error, and the real-time factor over the last window and over the
  motion phases (``diagnostics``);
* head camera topics ``/head_camera/rgb/image_raw``, ``/head_camera/depth/image_raw`` (32FC1, m),
  ``/head_camera/rgb/camera_info`` and ``/head_camera/points`` (PointCloud2 in ``world_frame``) at
  ``camera_rate_hz`` (low by default: rendering costs CPU).

The simulation runs as fast as the CPU allows while a primitive executes; between goals nothing is stepped.
"""
from __future__ import annotations

import json
import math
import os
import sys
import threading
import time
from pathlib import Path

import numpy as np
import rclpy
from bakebot_interfaces.action import RunPrimitive
from bakebot_interfaces.msg import ObjectState
from bakebot_interfaces.srv import WorldState
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Pose
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from sensor_msgs.msg import CameraInfo, Image, JointState, PointCloud2, PointField
from std_msgs.msg import String
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage
from geometry_msgs.msg import TransformStamped
from recipe_parser.diagnostics import diagnostic_array
from recipe_parser.shutdown import stop_on_signals

from . import checkpoint
from .diagnostics import BridgeDiagnostics
from .motion import Motion
from .perception import HeadCamera
from .primitives import Primitives, Settings
from .tf_frames import FrameTree, object_transforms, optical_frame

CAMERA_FRAME = 'head_camera_optical_frame'
from .world import DOOR_APPLIANCES, World, load_kitchen_config


def _pose(position, orientation) -> Pose:
    msg = Pose()
    if position is not None:
        msg.position.x, msg.position.y, msg.position.z = (float(v) for v in position)
    if orientation is not None:
        (msg.orientation.x, msg.orientation.y, msg.orientation.z,
         msg.orientation.w) = (float(v) for v in orientation)
    return msg


def _stamped(transforms, stamp) -> list:
    """tf_frames.Transform -> geometry_msgs/TransformStamped with one stamp."""
    out = []
    for t in transforms:
        m = TransformStamped()
        m.header.stamp = stamp
        m.header.frame_id = t.parent
        m.child_frame_id = t.child
        tr, rot = m.transform.translation, m.transform.rotation
        tr.x, tr.y, tr.z = t.xyz
        rot.x, rot.y, rot.z, rot.w = t.quat_xyzw
        out.append(m)
    return out


def params_to_dict(parameters) -> dict:
    """ActionParameter[] -> {name: float or str} (numeric values win; repeated 'ingredient' -> list)."""
    out: dict = {}
    for prm in parameters:
        value = float(prm.numeric_value) if prm.has_numeric else prm.value
        if prm.name in ('ingredient', 'ingredients'):   # repeated: one per ingredient (mise_en_place)
            out.setdefault('ingredients', []).append(prm.value)
            continue
        out[prm.name] = value
    return out


class Pr2SimBridge(Node):
    """The simulated PR2 as a ROS 2 node."""

    def __init__(self):
        super().__init__('pr2_sim_bridge')
        d = self._declare
        self.kitchen_config = d('kitchen_config', '', 'path of kitchen.yaml ("" = config/kitchen.yaml)')
        self.gui = d('gui', False, 'show the PyBullet GUI (needs a display)')
        self.js_rate = d('joint_state_rate_hz', 50.0, '/joint_states publish rate (Hz)', (1.0, 500.0))
        self.cam_rate = d('camera_rate_hz', 2.0, 'head camera publish rate (Hz); 0 disables', (0.0, 30.0))
        self.publish_cloud = d('publish_point_cloud', True, 'publish /head_camera/points')
        self.cloud_stride = d('point_cloud_stride', 2, 'use every n-th pixel in the point cloud')
        self.world_frame = d('world_frame', 'odom', 'frame of poses and of the point cloud')
        self.planner = d('planner', 'RRTConnect', 'OMPL planner of the arm motions')
        self.second_check = d('second_collision_check', 'coal',
                              "re-check of every planned path by a second library: coal | none")
        self.second_check_step_m = d('second_check_step_m', 0.01,
                                     'largest arm point motion between coal samples (m)', (1e-4, 0.1))
        self.second_check_step_deg = d('second_check_step_deg', 1.0,
                                       'largest joint motion between coal samples (deg)', (0.01, 10.0))
        self.publish_tf = d('publish_tf', True, 'publish /tf and /tf_static (base, objects; links see below)')
        self.tf_robot_links = d('tf_robot_links', True,
                                'robot links on /tf(_static); false when robot_state_publisher publishes them')
        self.checkpoint_path = Path(d('checkpoint_path', '', 'world checkpoint file ("" = under the ROS log dir)')
                                    or default_checkpoint_path())
        diag_period = d('diagnostics_period_s', 1.0, 'period of /diagnostics (s); 0 disables', (0.0, 60.0))
        diag_window = d('rtf_window_s', 10.0, 'wall-time window of the real-time factor on /diagnostics (s)',
                        (1.0, 600.0))
        defaults = Settings()
        settings = {}
        for name, val in vars(defaults).items():
            settings[name] = d(name, val, f'primitive setting {name} (see primitives.Settings)')
        cfg = load_kitchen_config(self.kitchen_config or None)
        self.world = World(cfg, gui=self.gui)
        self.motion = Motion(self.world, planner_name=self.planner,
                             second_check=self.second_check,
                             second_check_step_m=self.second_check_step_m,
                             second_check_step_rad=math.radians(self.second_check_step_deg))
        self.camera = HeadCamera(self.world)
        self.prims = Primitives(self.world, self.motion, self.camera, Settings(**settings))
        self._busy = threading.Lock()
        self._restore_checkpoint()
        self.diag = BridgeDiagnostics(lambda: self.world.sim_time, window_s=diag_window)
        self.world.advance_clock = self.diag.timed_wait(self.world.advance_clock)   # waits apart, as pr2-bench rtf

        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                             reliability=ReliabilityPolicy.RELIABLE)
        self.desc_pub = self.create_publisher(String, '/robot_description', latched)
        self.desc_pub.publish(String(data=self.world.robot_description))
        self.js_pub = self.create_publisher(JointState, '/joint_states', 10)
        self.frames = FrameTree(self.world.urdf_path, self.world_frame)
        if self.publish_tf:   # QoS of tf2_ros' TransformBroadcaster / StaticTransformBroadcaster
            self.tf_pub = self.create_publisher(TFMessage, '/tf', 100)
            self.tf_static_pub = self.create_publisher(TFMessage, '/tf_static', latched)
            self._publish_tf_static()
        self.rgb_pub = self.create_publisher(Image, '/head_camera/rgb/image_raw', 2)
        self.depth_pub = self.create_publisher(Image, '/head_camera/depth/image_raw', 2)
        self.info_pub = self.create_publisher(CameraInfo, '/head_camera/rgb/camera_info', 2)
        self.cloud_pub = self.create_publisher(PointCloud2, '/head_camera/points', 2)

        self.fast_group = ReentrantCallbackGroup()
        self.action_group = MutuallyExclusiveCallbackGroup()
        self.cam_group = MutuallyExclusiveCallbackGroup()
        # /joint_states from a dedicated thread on a fixed-rate schedule (executor timers in Python drift
        # below their rate when the simulation keeps the CPU busy)
        self._stop = threading.Event()
        self._js_thread = threading.Thread(target=self._joint_state_loop, name='joint_states', daemon=True)
        self._js_thread.start()
        if self.cam_rate > 0:
            self.create_timer(1.0 / self.cam_rate, self._publish_camera, callback_group=self.cam_group)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        if diag_period > 0:
            self.diag.sample()
            self.create_timer(diag_period, self._publish_diagnostics, callback_group=self.fast_group)
        self.create_service(WorldState, '/pr2/world_state', self._world_state, callback_group=self.fast_group)
        self.create_service(Trigger, '/pr2/reset', self._reset, callback_group=self.fast_group)
        self.action = ActionServer(self, RunPrimitive, '/pr2/run_primitive', self._execute,
                                   goal_callback=self._goal, cancel_callback=self._cancel,
                                   callback_group=self.action_group)
        self.get_logger().info(f'pr2_sim_bridge ready: {len(self.world.joint_names)} joints, '
                               f'IK {self.motion.ik_backend}, gui={self.gui}')

    def _declare(self, name, default, description, fp_range=None):
        desc = ParameterDescriptor(description=description)
        if fp_range is not None:
            desc.floating_point_range = [FloatingPointRange(from_value=fp_range[0], to_value=fp_range[1])]
        return self.declare_parameter(name, default, desc).value

    # ------------------------------------------------------------------ topics
    def _joint_state_loop(self) -> None:
        period = 1.0 / self.js_rate
        next_t = time.monotonic()
        while not self._stop.is_set():
            try:
                self._publish_joint_states()
            except Exception:  # noqa: BLE001 - shutting down
                if self._stop.is_set() or not rclpy.ok():
                    return
            next_t += period
            delay = next_t - time.monotonic()
            if delay < -5 * period:    # far behind (machine stalled): restart the schedule, no burst
                next_t = time.monotonic()
                delay = 0.0
            if delay > 0:              # a little behind: publish the missed ticks right away
                self._stop.wait(delay)

    def _publish_joint_states(self) -> None:
        names, pos, vel, _ = self.world.joint_snapshot()
        if not names:
            return
        msg = JointState()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.name = names
        msg.position = [float(v) for v in pos]
        msg.velocity = [float(v) for v in vel]
        self.js_pub.publish(msg)
        if self.publish_tf:
            base, poses = self.world.scene_snapshot()
            doors = {f'{k}_door': k for k in DOOR_APPLIANCES}   # hinge frames: child of the appliance
            tfs = [self.frames.base_transform(*base)] + object_transforms(
                self.world_frame, {k: v for k, v in poses.items() if k not in doors})
            for door, appliance in doors.items():
                if door in poses:
                    tfs += object_transforms(appliance, {door: poses[door]})
            if self.tf_robot_links:
                tfs += self.frames.moving_transforms(names, pos)
            self.tf_pub.publish(TFMessage(transforms=_stamped(tfs, msg.header.stamp)))

    def _publish_tf_static(self) -> None:
        tfs = object_transforms(self.world_frame, self.world.fixed_object_poses())
        tfs.append(optical_frame('head_tilt_link', CAMERA_FRAME, self.camera.mount))
        if self.tf_robot_links:
            tfs += self.frames.static_transforms()
        self.tf_static_pub.publish(TFMessage(transforms=_stamped(tfs, self.get_clock().now().to_msg())))

    def _publish_camera(self) -> None:
        subs = (self.rgb_pub.get_subscription_count() + self.depth_pub.get_subscription_count() +
                self.info_pub.get_subscription_count() + self.cloud_pub.get_subscription_count())
        if subs == 0:
            return   # rendering is the expensive part: only when someone listens
        cap = self.camera.capture(stride=1)
        stamp = self.get_clock().now().to_msg()
        h, w = cap['depth'].shape
        rgb = Image()
        rgb.header.stamp = stamp
        rgb.header.frame_id = CAMERA_FRAME
        rgb.height, rgb.width, rgb.encoding, rgb.step = h, w, 'rgb8', 3 * w
        rgb.data = np.ascontiguousarray(cap['rgb']).tobytes()
        self.rgb_pub.publish(rgb)
        depth = Image()
        depth.header = rgb.header
        depth.height, depth.width, depth.encoding, depth.step = h, w, '32FC1', 4 * w
        depth.data = np.ascontiguousarray(cap['depth'].astype(np.float32)).tobytes()
        self.depth_pub.publish(depth)
        info = CameraInfo()
        info.header = rgb.header
        info.height, info.width = h, w
        info.distortion_model = 'plumb_bob'
        info.d = [0.0] * 5
        info.k = [cap['fx'], 0.0, cap['cx'], 0.0, cap['fy'], cap['cy'], 0.0, 0.0, 1.0]
        info.r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
        info.p = [cap['fx'], 0.0, cap['cx'], 0.0, 0.0, cap['fy'], cap['cy'], 0.0, 0.0, 0.0, 1.0, 0.0]
        self.info_pub.publish(info)
        if self.publish_cloud:
            pts = cap['points_world'][::max(1, int(self.cloud_stride))].astype(np.float32)
            cloud = PointCloud2()
            cloud.header.stamp = stamp
            cloud.header.frame_id = self.world_frame
            cloud.height, cloud.width = 1, len(pts)
            cloud.fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1)
                            for i, n in enumerate('xyz')]
            cloud.is_bigendian = False
            cloud.point_step = 12
            cloud.row_step = 12 * len(pts)
            cloud.is_dense = True
            cloud.data = np.ascontiguousarray(pts).tobytes()
            self.cloud_pub.publish(cloud)

    def _publish_diagnostics(self) -> None:
        self.diag.sample()
        level, message = self.diag.level()
        self.diag_pub.publish(diagnostic_array(self.get_clock().now().to_msg(), f'{self.get_name()}: primitives',
                                               level, message, self.diag.values(), hardware_id='pr2_sim'))

    # ------------------------------------------------------------------ services
    def _world_state(self, request, response):
        try:
            st = self.world.state()
        except Exception as exc:  # noqa: BLE001 - a query must never kill the node
            response.ok = False
            response.error = f'{type(exc).__name__}: {exc}'
            return response
        response.ok = True
        response.sim_time_s = float(st['sim_time_s'])
        response.base_location = st['base_location']
        for o in st['objects']:
            msg = ObjectState()
            msg.name, msg.kind = o['name'], o['kind']
            msg.pose = _pose(o['position'], o['orientation'])
            msg.perceived = bool(o['perceived'])
            if o['perceived']:
                msg.perceived_pose = _pose(o['perceived_position'], o['perceived_orientation'])
            msg.contents = list(o['contents'])
            msg.particle_count = int(o['particle_count'])
            msg.holder = o['holder'] or ''
            response.objects.append(msg)
        oven = st['oven']
        response.oven_temperature_c = float(oven['temperature_c'])
        response.oven_setpoint_c = float(oven['setpoint_c'])
        response.oven_door_angle_rad = float(oven['door_angle_rad'])
        response.oven_contents = list(oven['contents'])
        # debug only (people, tools): the contract is the fields above
        st['perception_errors_m'] = dict(self.prims.perception_errors)
        st['metrics'] = self.prims.metrics
        response.debug_json = json.dumps(st)
        return response

    def _reset(self, request, response):
        if not self._busy.acquire(blocking=False):
            response.success = False
            response.message = 'busy: a primitive is running (cancel it first)'
            return response
        try:
            self.world.reset()
            self.motion.reset_planner()
            self.prims.perception_errors.clear()
            checkpoint.clear(self.checkpoint_path)
            response.success = True
            response.message = 'kitchen reset (no ingredients: run mise_en_place)'
            self.get_logger().info('world reset')
        except Exception as exc:  # noqa: BLE001
            response.success = False
            response.message = f'reset failed: {exc}'
        finally:
            self._busy.release()
        return response

    # ------------------------------------------------------------------ action
    def _goal(self, goal_request) -> GoalResponse:
        self.diag.goal_received()
        if self._busy.locked():
            self.get_logger().warn(f'rejecting {goal_request.primitive}: busy')
            self.diag.goal_refused(goal_request.primitive, 'busy')
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT

    def _cancel(self, goal_handle) -> CancelResponse:
        return CancelResponse.ACCEPT

    def _execute(self, goal_handle):
        goal = goal_handle.request
        result = RunPrimitive.Result()
        if not self._busy.acquire(blocking=False):
            result.outcome = RunPrimitive.Result.UNAVAILABLE
            result.failure_reason = 'busy: another primitive is running'
            self.diag.goal_refused(goal.primitive, 'busy')
            goal_handle.abort()
            return result
        self.diag.goal_started(goal.primitive)
        res = None
        try:
            self.get_logger().info(f'primitive {goal.primitive}({goal.target} -> {goal.destination})')

            def feedback(i, n, motion, detail):
                fb = RunPrimitive.Feedback()
                fb.motion_index, fb.motion_total, fb.motion, fb.detail = int(i), int(n), motion, detail
                goal_handle.publish_feedback(fb)

            res = self.prims.run(goal.primitive, goal.target, goal.destination,
                                 params_to_dict(goal.parameters), feedback=feedback,
                                 canceled=lambda: goal_handle.is_cancel_requested or self._stop.is_set())
            if not self._stop.is_set():
                self._save_checkpoint()
        finally:
            self._busy.release()
            if res is None:   # run() raised
                self.diag.goal_ended(goal.primitive, 'failed', 'internal error')
        result.outcome = res.outcome
        result.failure_reason = res.failure_reason
        result.detail = res.detail
        result.sim_duration_s = float(res.sim_duration_s)
        result.motion_steps_done = int(res.motion_steps_done)
        canceled = goal_handle.is_cancel_requested and not res.success
        self.diag.goal_ended(goal.primitive, RunPrimitive.Result.CANCELED if canceled else res.outcome,
                             res.failure_reason)
        if canceled:
            result.outcome = RunPrimitive.Result.CANCELED
            goal_handle.canceled()
            self.get_logger().info(f'{goal.primitive} canceled')
        elif res.success:
            goal_handle.succeed()
            self.get_logger().info(f'{goal.primitive}: {res.detail}')
        else:
            goal_handle.abort()
            self.get_logger().error(f'{goal.primitive} failed: {res.failure_reason}')
        return result

    def _save_checkpoint(self) -> None:
        """The world after this primitive, on disk before its result goes out."""
        try:
            checkpoint.save(self.checkpoint_path, checkpoint.capture(self.world, self.prims))
        except OSError as exc:
            self.get_logger().error(f'world checkpoint not written to {self.checkpoint_path}: {exc}')

    def _restore_checkpoint(self) -> None:
        """A respawned bridge continues with the world the previous one left."""
        try:
            data = checkpoint.load(self.checkpoint_path)
            if data is None:
                return
            checkpoint.restore(self.world, data, self.prims, self.motion)
            self.get_logger().info(
                f'world restored from {self.checkpoint_path}: sim time {self.world.sim_time:.1f} s, '
                f'{len(self.world.particles)} particles, oven {self.world.oven.temperature_c:.0f} degC')
        except checkpoint.CheckpointError as exc:
            bad = self.checkpoint_path.with_suffix('.bad')
            self.checkpoint_path.replace(bad)
            self.get_logger().error(f'world checkpoint not restored ({exc}); kept as {bad}, fresh kitchen')

    def destroy_node(self):
        """Stop the simulation too."""
        self._stop.set()
        self._js_thread.join(timeout=1.0)
        try:
            self.world.close()
        finally:
            super().destroy_node()


def default_checkpoint_path() -> Path:
    """One checkpoint per ROS domain under the ROS log directory (graphs on other domains do not share it)."""
    from rclpy.logging import get_logging_directory
    domain = os.environ.get('ROS_DOMAIN_ID', '0') or '0'
    return Path(get_logging_directory()) / 'pr2_sim_bridge' / f'world_domain{domain}.json'


def main(args=None) -> int:
    """Entry point ``pr2_sim_bridge``: runs until SIGINT/SIGTERM; any number of them still exits 0."""
    stop = stop_on_signals()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    # the simulation thread holds the GIL in long C calls: switch threads often so /joint_states keeps time
    sys.setswitchinterval(0.001)
    node = None
    executor = MultiThreadedExecutor(num_threads=4)
    try:
        node = Pr2SimBridge()
        executor.add_node(node)
        spin = threading.Thread(target=executor.spin, name='pr2_sim_bridge_spin', daemon=True)
        spin.start()
        while not stop.wait(0.2) and spin.is_alive():
            pass
    except ExternalShutdownException:
        pass
    finally:
        if node is not None:
            node.prims.stopping = True
            node._stop.set()            # a running primitive sees it as a cancel and returns
            if node._busy.acquire(timeout=3.0):   # ... before the physics it steps is torn down
                node._busy.release()
        executor.shutdown(timeout_sec=5.0)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
