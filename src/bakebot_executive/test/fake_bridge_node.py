"""A fake pr2_sim_bridge for the executive's node tests: a real rclpy action server we control.

/pr2/run_primitive (RunPrimitive): each goal takes --primitive-s seconds in 3 motion steps with
feedback, honours cancel, fails as scripted (--fail pour:1 = the first pour fails), answers
'unsupported primitive' for --unsupported names, reports a pour of --lose INGREDIENT done without
doing it. /pr2/world_state (WorldState) from a tiny world model (the unit tests' FakeBridge; object
states in debug_json, as the real bridge). /joint_states at 50 Hz as the heartbeat. Prints one line per
event (GOAL, DONE, CANCELED) to stdout for the tests to read.
"""
import argparse
import json
import sys
import threading
import time

import rclpy
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from sensor_msgs.msg import JointState

from bakebot_interfaces.action import RunPrimitive
from bakebot_interfaces.msg import ObjectState
from bakebot_interfaces.srv import WorldState

from bakebot_executive.convert import param_from_msg
from fakes import FakeBridge
from bakebot_executive.primitives import MotionPrimitive


class FakeBridgeNode(Node):
    """Fake bridge."""

    def __init__(self, opts):
        super().__init__('fake_pr2_sim_bridge')
        self.opts = opts
        self.fails = {}
        for item in opts.fail:
            name, _, n = item.partition(':')
            self.fails[name] = int(n or 1)
        self.slow = {name: float(s) for name, _, s in (item.partition(':') for item in opts.slow)}
        self.world = FakeBridge(unsupported=opts.unsupported)
        self.lock = threading.Lock()
        group = ReentrantCallbackGroup()
        self.server = ActionServer(self, RunPrimitive, '/pr2/run_primitive', self.execute,
                                   goal_callback=lambda g: GoalResponse.ACCEPT,
                                   cancel_callback=lambda g: CancelResponse.ACCEPT, callback_group=group)
        self.create_service(WorldState, '/pr2/world_state', self.world_state, callback_group=group)
        self.js = self.create_publisher(JointState, '/joint_states', 10)
        if not opts.no_heartbeat:
            self.create_timer(0.02, self.beat, callback_group=group)

    def beat(self):
        msg = JointState()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.name = ['torso_lift_joint']
        msg.position = [0.1]
        self.js.publish(msg)

    def world_state(self, _req, resp):
        with self.lock:
            w = self.world.world_state()
        resp.ok = True
        resp.base_location = 'table'
        resp.oven_setpoint_c = w.oven_setpoint_c
        resp.oven_temperature_c = w.oven_temperature_c
        for o in w.objects.values():
            m = ObjectState(name=o.name, kind=o.kind, contents=list(o.contents), particle_count=o.particle_count,
                            holder=o.holder)
            resp.objects.append(m)
        resp.debug_json = json.dumps({'objects': [{'name': o.name, 'state': o.state} for o in w.objects.values()]})
        return resp

    def duration(self, primitive):
        """--slow PRIMITIVE:S overrides --primitive-s for one primitive (a kill then lands inside it)."""
        return self.slow.get(primitive, self.opts.primitive_s)

    def execute(self, gh):
        g = gh.request
        print(f'GOAL {g.primitive} {g.target} {g.destination} '
              + ' '.join(f'{p.name}={p.value}' for p in g.parameters), flush=True)
        goal = MotionPrimitive(g.primitive, g.target, g.destination, tuple(param_from_msg(p) for p in g.parameters))
        res = RunPrimitive.Result()
        steps = self.opts.steps
        for i in range(steps):
            if gh.is_cancel_requested:
                print(f'CANCELED {g.primitive}', flush=True)
                gh.canceled()
                res.outcome, res.failure_reason = RunPrimitive.Result.CANCELED, 'canceled'
                return res
            fb = RunPrimitive.Feedback(motion_index=i, motion_total=steps, motion=f'{g.primitive}_{i}')
            gh.publish_feedback(fb)
            time.sleep(self.duration(g.primitive) / steps)
        if self.fails.get(g.primitive, 0) > 0:
            self.fails[g.primitive] -= 1
            res.outcome = RunPrimitive.Result.FAILED
            res.failure_reason = f'{g.primitive}: grasp failed (scripted)'
            print(f'FAILED {g.primitive}', flush=True)
            gh.succeed()
            return res
        with self.lock:
            lost = g.primitive == 'pour' and g.target == self.opts.lose
            r = self.world.run_primitive(MotionPrimitive('wait') if lost else goal)
        res.outcome = r.status.value   # the fake's PrimitiveStatus: the same strings as the Result constants
        res.failure_reason = r.reason
        res.motion_steps_done = steps
        res.sim_duration_s = self.duration(g.primitive)
        print(f'DONE {g.primitive} {r.ok}', flush=True)
        gh.succeed()
        return res


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--primitive-s', type=float, default=0.1)
    ap.add_argument('--fail', nargs='*', default=[])
    ap.add_argument('--unsupported', nargs='*', default=[])
    ap.add_argument('--no-heartbeat', action='store_true')
    ap.add_argument('--slow', nargs='*', default=[], help='PRIMITIVE:SECONDS, e.g. mix:8')
    ap.add_argument('--lose', default='', help='a pour of this ingredient succeeds without moving it')
    ap.add_argument('--steps', type=int, default=3, help='motion steps per goal (cancel is checked between)')
    opts, rest = ap.parse_known_args()
    rclpy.init(args=rest)
    node = FakeBridgeNode(opts)
    ex = MultiThreadedExecutor(num_threads=4)
    ex.add_node(node)
    print('READY', flush=True)
    try:
        ex.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
