"""A sheet pushed towards the robot is still fetched: found by its lip though it overhangs the table's
near edge, and reached by stepping back (RISeC batch runs and a demo lost their bake to a sheet 4 cm
closer than its home: "IK found no solution for the left arm")."""
import pybullet as p
from pr2_sim_bridge.primitives import Primitives
from pr2_sim_bridge.world import World


def test_a_sheet_pushed_towards_the_robot_is_found_and_fetched():
    dx = -0.045
    w = World()
    try:
        prims = Primitives(w)
        sheet = w.objects['cookie_sheet']
        pos, orn = w.pose('cookie_sheet')
        p.resetBasePositionAndOrientation(sheet.body, [pos[0] + dx, pos[1], pos[2]], orn, physicsClientId=w.client)
        w.step(30)
        r = prims.run('cool', 'cookie_sheet', '', {'duration': 60})
        assert r.success, r.failure_reason
        assert r.data['placed_on'] == 'cooling_rack'
        assert prims.perception_errors['cookie_sheet'] < 0.01
        assert sheet.holder == 'table'
    finally:
        w.close()
