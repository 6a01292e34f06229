"""Door appliances (oven, fridge) and the cookie sheet: find the handle, open and shut the door, carry
the sheet in, out and onto a surface. Used by bake, cool and refrigerate."""
from __future__ import annotations

import math

import numpy as np

from .. import perception as P
from ..motion import quat_from_axes, quat_matrix
from .base import StepFailed
from .handling import Handling


class ApplianceHandling(Handling):
    """Doors and sheet transport."""

    def _oven_base(self, appliance: str = 'oven') -> tuple[float, float]:
        return tuple(self.w.cfg['robot'][f'{appliance}_base_xy'])

    def perceive_handle(self, appliance: str = 'oven') -> np.ndarray:
        """Locate the oven's (or fridge's) handle in the head camera's point cloud; sets its perceived pose."""
        oc = self.w.objects[appliance].geometry
        guess = np.array([oc['front_x'] - 0.05, oc['center_y'], oc['hinge_z'] + oc['handle_height']])
        self.m.point_head(guess)
        cap = self.cam.capture()
        lo = [oc['front_x'] - 0.25, oc['center_y'] - oc['outer'][1] / 2 - 0.05, oc['hinge_z'] + 0.03]
        hi = [oc['front_x'] + 0.05, oc['center_y'] + oc['outer'][1] / 2 + 0.05, oc['hinge_z'] + oc['outer'][2] + 0.05]
        try:
            centre, info = P.locate_handle(cap['points_world'], lo, hi)
        except ValueError as exc:
            raise StepFailed(f'perception: {appliance} handle not found ({exc})') from exc
        err = float(np.linalg.norm(centre - self.w.handle_position(appliance)))
        self.perception_errors[f'{appliance}_handle'] = err
        self.w.objects[appliance].perceived_pose = (centre.tolist(), [0, 0, 0, 1])
        return centre

    def _go_to_oven(self, appliance: str = 'oven') -> np.ndarray:
        """Drive to the oven or the fridge (open loop), then servo the base on the detected handle."""
        bx, by = self._oven_base(appliance)
        self._drive(bx, by, appliance)
        h = self.perceive_handle(appliance)
        oc = self.w.objects[appliance].geometry
        # servo: put the handle at its nominal place relative to the base (right shoulder in line)
        nominal = np.array([oc['front_x'] - oc['door_thickness'] - oc['handle_offset'] + 0.01 - bx,
                            oc['center_y'] - by - 0.19])
        dx = (h[0] - bx) - nominal[0]
        dy = (h[1] - by) - nominal[1]
        if abs(dx) > 0.005 or abs(dy) > 0.005:
            self._drive(bx + dx, by + dy, appliance)
            h = self.perceive_handle(appliance)
        return h

    def open_door(self, appliance: str = 'oven') -> None:
        """Grasp the handle, pull it along the door arc, let go: the door falls fully open."""
        oc = self.w.objects[appliance].geometry
        if self.w.door_angle(appliance) >= self.w.cfg[appliance]['door_open_min_rad']:
            return
        h = self._go_to_oven(appliance)
        arm = 'r'
        quat = quat_from_axes([1, 0, 0], [0, 0, 1])
        self._step('grasp_handle', f'handle seen at ({h[0]:.2f}, {h[1]:.2f}, {h[2]:.2f})')
        self._ok(self.m.move_arm_to_pose(arm, h + [-0.08, 0, 0], quat), 'reach the handle')
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
        self._ok(self.m.move_cartesian(arm, h + [0.005, 0, 0], quat, step_m=0.01), 'approach the handle')
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_closed'])
        tool, _ = self.w.tool_pose(arm)
        if np.linalg.norm(tool - self.w.handle_position(appliance)) > 0.025:
            self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
            raise StepFailed(f'missed the {appliance} handle by {np.linalg.norm(tool - self.w.handle_position(appliance)):.3f} m')
        self.w.attach(arm, appliance, p2p=True)
        self._step('open_door', 'pull along the door arc')
        hinge = np.array([oc['front_x'], h[1], oc['hinge_z']])
        rel = h - hinge
        radius = math.hypot(rel[0], rel[2])
        a0 = math.atan2(-rel[0], rel[2])      # angle of the handle from vertical, towards the robot
        way = []
        target = self.s.door_open_push_rad
        for k in range(1, 11):
            a = a0 + (target) * k / 10
            pt = hinge + np.array([-radius * math.sin(a), 0, radius * math.cos(a)])
            way.append((pt, quat))
        r = self.m.follow_poses(arm, way)
        self.w.detach(arm)
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
        tp, tq = self.w.tool_pose(arm)
        self.m.move_cartesian(arm, tp + [-0.06, 0, 0.05], tq)
        self.w.step(int(1.0 / self.w.dt))
        ang = self.w.door_angle(appliance)
        self._home_arm(arm)
        if ang < self.w.cfg[appliance]['door_open_min_rad']:
            raise StepFailed(f'{appliance} door only opened to {math.degrees(ang):.0f} deg' +
                             ('' if r.ok else f' ({r.reason})'))

    def close_door(self, arm: str = 'r', appliance: str = 'oven') -> None:
        """Take the handle of the open door again and lift it along the arc until the door is shut."""
        oc = self.w.objects[appliance].geometry
        self._step('close_door', 'lift the door by its handle')
        if self.w.door_angle(appliance) <= self.w.cfg[appliance]['door_closed_max_rad']:
            return
        bx, by = self._oven_base(appliance)
        self._drive(bx, oc['center_y'] + 0.19, appliance)
        ang = self.w.door_angle(appliance)
        # the handle of the open door, from the perceived closed-door handle and the hinge model
        hc = np.array(self.w.objects[appliance].perceived_pose[0]) if self.w.objects[appliance].perceived_pose \
            else np.array([oc['front_x'] - 0.05, oc['center_y'], oc['hinge_z'] + oc['handle_height']])
        hinge = np.array([oc['front_x'], hc[1], oc['hinge_z']])
        rel = hc - hinge
        radius = math.hypot(rel[0], rel[2])
        a0 = math.atan2(-rel[0], rel[2])

        def handle_at(theta):
            a = a0 + theta
            return hinge + np.array([-radius * math.sin(a), 0, radius * math.cos(a)])
        quat = quat_from_axes([1, 0, 0], [0, 0, 1])
        h = handle_at(ang)
        self._ok(self.m.move_arm_to_pose(arm, h + [-0.08, 0, 0], quat), 'reach the open door handle')
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
        self._ok(self.m.move_cartesian(arm, h + [0.005, 0, 0], quat, step_m=0.01), 'approach the handle')
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_closed'])
        tool, _ = self.w.tool_pose(arm)
        if np.linalg.norm(tool - self.w.handle_position(appliance)) > 0.03:
            raise StepFailed(f'missed the open door handle by {np.linalg.norm(tool - self.w.handle_position(appliance)):.3f} m')
        self.w.attach(arm, appliance, p2p=True)
        n = 16
        # aim a little past closed: the door stops against the frame (joint limit)
        way = [(handle_at(ang - (ang + 0.06) * k / n), quat) for k in range(1, n + 1)]
        r = self.m.follow_poses(arm, way)
        self.w.detach(arm)
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
        tp, tq = self.w.tool_pose(arm)
        self.m.move_cartesian(arm, tp + [-0.08, 0, 0], tq)
        self.w.step(int(0.3 / self.w.dt))
        self._home_arm(arm)
        ang = self.w.door_angle(appliance)
        if ang > self.w.cfg[appliance]['door_closed_max_rad']:
            raise StepFailed(f'{appliance} door still open at {math.degrees(ang):.0f} deg' +
                             ('' if r.ok else f' ({r.reason})'))

    def _grasp_sheet(self, arm: str, centre, in_oven: bool = False, appliance: str = 'oven') -> None:
        """Pinch the sheet's near lip (centre = perceived or known sheet centre)."""
        sg = self.w.objects['cookie_sheet'].geometry
        # pitched 0.2 rad down: keeps the wrist away from its straight (singular) configuration
        quat = quat_from_axes([math.cos(0.2), 0, -math.sin(0.2)], [0, 0, 1])
        lip = np.asarray(centre) + np.array([sg['lip_x'], 0, sg['lip_z']])
        self._step('grasp_sheet', f'{arm} arm at the lip')
        if not in_oven:   # pre-grasp a little higher: the fingers clear the table
            self._ok(self.m.move_arm_to_pose(arm, lip + [-0.07, 0, 0.03], quat), 'reach the sheet')
        else:   # planned to a safe point in front of the cavity, then straight in over the open door
            front = np.array([self.w.objects[appliance].geometry['front_x'] - 0.15, lip[1], lip[2] + 0.16])
            self._ok(self.m.move_arm_to_pose(arm, front, quat), 'reach in front of the oven')
            self._ok(self.m.move_cartesian(arm, [front[0], lip[1], lip[2] + 0.02], quat), 'down to the cavity')
            self._ok(self.m.move_cartesian(arm, lip + [-0.07, 0, 0.02], quat), 'reach into the oven')
        self._ok(self.m.move_cartesian(arm, lip + [-0.07, 0, 0.0], quat, step_m=0.01), 'line up with the lip')
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
        self._ok(self.m.move_cartesian(arm, lip, quat, step_m=0.01), 'approach the sheet lip')
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_closed'])
        tool, _ = self.w.tool_pose(arm)
        pos, orn = self.w.pose('cookie_sheet')
        local = quat_matrix(orn).T @ (tool - pos)
        ok = -sg['size'][0] / 2 - 0.03 - 0.008 <= local[0] <= -sg['size'][0] / 2 + 0.004 and \
            abs(local[2] - sg['lip_z']) < 0.012 and abs(local[1]) < sg['size'][1] / 2
        if not ok:
            self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
            raise StepFailed(f'missed the cookie sheet lip (tool at {np.round(local, 3).tolist()} in the sheet)')
        self.w.attach(arm, 'cookie_sheet')

    def _fetch_sheet(self, target: str, put_at=None) -> None:
        """Pick the sheet up by its lip (left arm) and lift it: from the table where perception
        finds it, or from where the robot put it (``put_at``, e.g. the cooling rack)."""
        sheet = self.w.objects[target]
        if put_at is None:
            sy = (sheet.perceived_pose[0][1] if sheet.perceived_pose else sheet.geometry['home_xy'][1])
            self._drive_for_arm('l', sy)
            self.perceive([target])
            sc = self._perceived(target)
            # a sheet pushed towards the robot is too close for the arm from the usual place (IK fails 3 cm
            # in): step back so the lip is as far away as when the sheet is at home. (Pushed away it is
            # reached from here; stepping in then ran the fingers short of the lip.)
            dx = float(sc[0] - sheet.geometry['home_xy'][0])
            if dx < -0.015:
                self._drive_for_arm('l', sc[1], shift_x=dx)
                self.perceive([target])
                sc = self._perceived(target)
        else:
            self._drive(self._table_x(), put_at[1] - 0.19, 'table')
            sc, _ = self.w.pose(target)
        self.w.wake(target)   # before the grasp: the dough's weight holds the sheet down while the gripper closes
        self._grasp_sheet('l', sc)
        self._step('lift_sheet', '')
        tp, tq = self.w.tool_pose('l')
        self._ok(self.m.move_cartesian('l', tp + [0, 0, 0.09], tq), 'lift the sheet')

    def _sheet_into(self, target: str, appliance: str) -> str:
        """Open the appliance, carry the sheet from the table onto its floor, shut the door.
        Returns why it failed ('' when the sheet is inside)."""
        self._step(f'drive_to_{appliance}', 'open-loop, then servo on the handle')
        self.open_door(appliance)
        self._step('drive_to_table', '')
        self._fetch_sheet(target)
        oc = self.w.objects[appliance].geometry
        self._step(f'carry_to_{appliance}', '')
        obx, _ = self._oven_base(appliance)
        ix = float(self.w.cfg['robot'][f'{appliance}_insert_base_x'])
        self._drive(obx, oc['center_y'] - 0.19, appliance)
        # insert: line up in front of the cavity, drive in, slide the sheet onto the floor
        self._step('insert_sheet', '')
        sg = self.w.objects[target].geometry
        tp, tq = self.w.tool_pose('l')
        # tool targets: the lip just inside the door plane, the sheet 2 cm above the rack
        z_in = oc['floor_z'] + 0.02 + sg['lip_z']
        x_in = oc['front_x'] + 0.025
        self._ok(self.m.move_cartesian('l', [tp[0], oc['center_y'], z_in + 0.02], tq),
                 f'line up with the {appliance}')
        self._drive(ix, oc['center_y'] - 0.19, appliance)
        tp, tq = self.w.tool_pose('l')
        self._ok(self.m.move_cartesian('l', [x_in, oc['center_y'], z_in + 0.02], tq, step_m=0.02), 'slide in')
        self._ok(self.m.move_cartesian('l', [x_in, oc['center_y'], z_in], tq, step_m=0.01), 'set down')
        self.release('l')
        tp, tq = self.w.tool_pose('l')
        self._ok(self.m.move_cartesian('l', tp + [-0.1, 0, 0.0], tq), 'withdraw')
        self._drive(obx, oc['center_y'] - 0.19, appliance)
        self._home_arm('l')
        self.w.step(int(0.3 / self.w.dt))
        if target not in self.w.objects_in(appliance):
            spos, sq = self.w.pose(target)
            lo, hi = self.w.aabb(target)
            return (f'the sheet is not inside the {appliance} after inserting it (it is on '
                    f'{self.w.support_of(target)} at {np.round(spos, 3).tolist()}, tilted '
                    f'{math.degrees(2 * math.acos(min(1.0, abs(sq[3])))):.1f} deg, box '
                    f'{np.round(lo, 3).tolist()} - {np.round(hi, 3).tolist()})')
        self.w.objects[target].holder = appliance
        self.w.sleep(target)   # the dough rests on the still sheet: no physics for it while the door shuts
        self._drive(obx, oc['center_y'], appliance)
        self.close_door('r', appliance)
        return ''

    def _sheet_out_of(self, target: str, appliance: str) -> int:
        """Open the appliance, take the sheet out, put it back in its place on the table, shut the
        door; returns the particles still on the sheet."""
        sheet = self.w.objects[target]
        sg = sheet.geometry
        obx, _ = self._oven_base(appliance)
        oc = self.w.objects[appliance].geometry
        self.open_door(appliance)
        self._drive(obx, oc['center_y'] - 0.19, appliance)
        self._step('take_out', '')
        spos, _ = self.w.pose(target)   # the sheet sits where the robot put it (checked on the way in)
        self.w.wake(target)   # before the grasp: the dough's weight holds the sheet down while the gripper closes
        self._grasp_sheet('l', spos, in_oven=True, appliance=appliance)
        tp, tq = self.w.tool_pose('l')
        self._ok(self.m.move_cartesian('l', tp + [0, 0, 0.015], tq, step_m=0.01), f'lift off the {appliance} floor')
        self._ok(self.m.move_cartesian('l', tp + [-0.1, 0, 0.015], tq), 'pull the sheet out')
        self._drive(obx, oc['center_y'] - 0.19, appliance)
        tp, tq = self.w.tool_pose('l')
        self._ok(self.m.move_cartesian('l', tp + [-0.1, 0, 0.0], tq), f'clear the {appliance}')
        self._step('carry_to_table', '')
        self._set_sheet_down(target, sheet.geometry['home_xy'], self.w.cfg['table']['height_m'], 'table')
        n_after = sum(self.w.contents(target).values())
        # back to shut the door (the sheet is safe on the table)
        self._step(f'drive_to_{appliance}', 'close the door')
        self.close_door('r', appliance)
        self._home_base()
        sheet.holder = self.w.support_of(target)
        return n_after

    def _set_sheet_down(self, target: str, xy, top: float, location: str) -> None:
        """Carry the held sheet (left arm, by its lip) over ``xy`` and set it down on a surface at
        height ``top``; let go and tuck the arm."""
        sg = self.w.objects[target].geometry
        self._drive(self._table_x(), xy[1] - 0.19, location)
        tp, tq = self.w.tool_pose('l')
        lip = np.array([xy[0] + sg['lip_x'], xy[1], top + sg['lip_z']])
        self._ok(self.m.move_cartesian('l', lip + [0, 0, 0.04], tq), f'sheet over the {location}')
        self._ok(self.m.move_cartesian('l', lip + [0, 0, 0.004], tq, step_m=0.01), 'set down')
        self.release('l', retreat=[-0.06, 0, 0.03])
        self._home_arm('l')
        self.w.step(int(0.3 / self.w.dt))
        self.w.objects[target].holder = self.w.support_of(target)
        self.w.sleep(target)   # set down and let go: its dough rests until the sheet is picked up again
        self.w.objects[target].perceived_pose = None   # looked for afresh next time
