"""Perception and handling shared by the families: perceive the table, grasp and release bowls by the
rim, take utensils from their stands, tilt and shake a held bowl."""
from __future__ import annotations

import math

import numpy as np

from .. import perception as P
from ..motion import quat_from_axes, quat_matrix
from ..scene import CONTAINER_KINDS
from .base import CLOCK, CLOCK_DIR, Canceled, PrimitivesBase, StepFailed


class Handling(PrimitivesBase):
    """Seeing and holding things: what every family that moves objects builds on."""

    # ------------------------------------------------------------------ perception
    def perceive(self, names: list[str], look_at=None) -> dict[str, float]:
        """Look at the expected place of ``names``, segment the table, set their perceived poses.

        Returns name -> xy error (m) against ground truth (scoring only). Raises StepFailed when an
        object is not found.
        """
        w = self.w
        exp = {}
        for n in names:
            obj = self._obj(n)
            exp[n] = np.array(obj.perceived_pose[0][:2] if obj.perceived_pose else obj.geometry['home_xy'])
        centre = np.mean(list(exp.values()), axis=0) if look_at is None else np.asarray(look_at)[:2]
        top = w.cfg['table']['height_m']
        self.m.point_head([centre[0], centre[1], top])
        cap = self.cam.capture()
        tc = w.cfg['table']
        # 6 cm past the near edge: a tray pushed towards the robot overhangs it, lip first (cut off at the edge,
        # its lip was found 1-3 cm too far and the grasp closed inside the lip)
        lo = [tc['center_xy'][0] - tc['size_m'][0] / 2 - 0.06, tc['center_xy'][1] - tc['size_m'][1] / 2, top - 0.05]
        hi = [tc['center_xy'][0] + tc['size_m'][0] / 2, tc['center_xy'][1] + tc['size_m'][1] / 2, top + 0.4]
        try:
            seg = P.segment_tabletop(cap['points_world'], lo, hi)
        except ValueError as exc:
            raise StepFailed(f'perception: {exc}') from exc
        matched = P.match_layout(seg.clusters, exp, gate_m=self.s.perception_gate_m)
        errors = {}
        for n in names:
            obj = w.objects[n]
            c = matched.get(n)
            guess = c.centre_xy if c is not None else exp[n]
            try:
                if obj.kind in ('ingredient_bowl', 'mixing_bowl'):
                    g = obj.geometry
                    xy, _, _ = P.refine_round(seg.points, guess, g['outer_radius'], seg.table_z + g['height'])
                elif obj.kind == 'cookie_sheet':
                    g = obj.geometry
                    try:   # the raised lip is the tray's least ambiguous part
                        xy, _ = P.refine_tray(seg.points, guess, g['size'], seg.table_z + g['lip_z'] + g['thickness'] / 2,
                                              g['lip_x'], 0.03)
                    except ValueError:
                        xy, _ = P.refine_box(seg.points, guess, g['size'], seg.table_z + 0.004,
                                             seg.table_z + g['rim_height'] + 0.01)
                elif c is not None:
                    xy = c.centre_xy
                else:
                    raise ValueError('no cluster')
            except ValueError as exc:
                raise StepFailed(f"perception: '{n}' not found on the table ({exc})") from exc
            if c is None and np.linalg.norm(xy - exp[n]) > self.s.perception_gate_m:
                xy = self._displaced(n, seg, matched, names)
                if xy is None:
                    raise StepFailed(f"perception: '{n}' not found near its expected place")
            pos = np.array([xy[0], xy[1], seg.table_z])
            obj.perceived_pose = (pos.tolist(), [0.0, 0.0, 0.0, 1.0])
            gt, _ = w.pose(n)
            errors[n] = float(np.linalg.norm(gt[:2] - xy))
            self.perception_errors[n] = errors[n]
        return errors

    def _displaced(self, name: str, seg, matched: dict, names: list[str]):
        """Where a bowl pushed off its expected place is now (a unique unexplained cluster of its size), or None."""
        obj = self.w.objects[name]
        if obj.kind not in ('ingredient_bowl', 'mixing_bowl'):
            return None
        g = obj.geometry
        others = [np.array(o.perceived_pose[0][:2] if o.perceived_pose else o.geometry['home_xy'])
                  for o in self.w.objects.values()
                  if o.name != name and o.holder == 'table' and 'home_xy' in o.geometry]
        c = P.find_displaced(seg.clusters, list(matched.values()), others, g['outer_radius'],
                             seg.table_z + g['height'] + g.get('flange_thickness', 0.0), self.s.perception_gate_m)
        if c is None:
            return None
        try:
            xy, _, _ = P.refine_round(seg.points, c.centre_xy, g['outer_radius'], seg.table_z + g['height'])
        except ValueError:
            return None
        return xy

    def _perceived(self, name: str) -> np.ndarray:
        obj = self.w.objects[name]
        if obj.perceived_pose is None:
            self.perceive([name])
        return np.array(obj.perceived_pose[0])

    # ------------------------------------------------------------------ grasps
    def _rim_grasp_pose(self, name: str, clock: str, centre=None):
        """Tool pose pinching the rim flange at a clock position (perceived centre)."""
        obj = self.w.objects[name]
        g = obj.geometry
        c = self._perceived(name) if centre is None else np.asarray(centre)
        u = np.array([*CLOCK_DIR[clock], 0.0])
        rg = g['inner_radius'] + g['wall'] + g['flange_width'] * 0.5
        pos = c + u * rg + np.array([0, 0, g['height'] - g['flange_thickness'] / 2 + 0.0005])
        quat = quat_from_axes(-u, [0, 0, 1])
        return pos, quat, u

    def _rim_grasp_ok(self, arm: str, name: str) -> tuple[bool, str]:
        """World check: is the closed gripper's tool point on the real flange?"""
        obj = self.w.objects[name]
        g = obj.geometry
        tool, _ = self.w.tool_pose(arm)
        pos, orn = self.w.pose(name)
        local = quat_matrix(orn).T @ (tool - pos)
        r = math.hypot(local[0], local[1])
        r0, r1 = g['inner_radius'] + g['wall'], g['inner_radius'] + g['wall'] + g['flange_width']
        zf = g['height'] - g['flange_thickness'] / 2
        tol = self.s.grasp_tolerance_m
        if not (r0 + 0.002 - tol * 0.25 <= r <= r1 + tol * 0.5) or abs(local[2] - zf) > tol:
            return False, f'fingers missed the rim (tool {r - (r0 + r1) / 2:+.3f} m radial, ' \
                          f'{local[2] - zf:+.3f} m vertical from the flange)'
        return True, ''

    def grasp_bowl(self, arm: str, name: str, start_clock: str = '6') -> str:
        """Grasp a bowl's rim at a cardinal orientation, trying the next one on failure."""
        order = list(CLOCK)
        i0 = order.index(start_clock) if start_clock in order else 2
        tried = []
        for k in range(4):
            clock = order[(i0 + k) % 4]
            self._step(f'grasp_rim_{clock}_oclock', f'{arm} arm, {name}')
            pos, quat, u = self._rim_grasp_pose(name, clock)
            pre = pos + u * 0.07 + np.array([0, 0, 0.03])   # above the table: the fingers clear it
            r = self.m.move_arm_to_pose(arm, pre, quat)
            if r.reason == 'canceled':
                raise Canceled()
            if not r.ok:
                tried.append(f'{clock}: {r.reason}')
                continue
            self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
            r = self.m.move_cartesian(arm, pos, quat, step_m=0.01)
            if not r.ok:
                tried.append(f'{clock}: approach {r.reason}')
                self.m.move_cartesian(arm, pre, quat)
                continue
            self.m.set_gripper(arm, self.w.cfg['robot']['gripper_closed'])
            ok, why = self._rim_grasp_ok(arm, name)
            if ok:
                self.w.attach(arm, name)
                return clock
            tried.append(f'{clock}: {why}')
            self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
            self.m.move_cartesian(arm, pre, quat)
            self.w.objects[name].perceived_pose = None   # look again before the next orientation
        raise StepFailed(f'could not grasp {name} at any rim orientation ({"; ".join(tried)})')

    def release(self, arm: str, retreat=None) -> None:
        """Open the gripper, drop the constraint, back off along ``retreat`` (world vector)."""
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
        self.w.detach(arm)
        if retreat is not None:
            tp, tq = self.w.tool_pose(arm)
            self.m.move_cartesian(arm, tp + np.asarray(retreat), tq)

    def grasp_utensil(self, arm: str, tool: str) -> None:
        """Take a utensil (spatula, knife) out of its stand: top-down grasp of the handle."""
        self._step(f'grasp_{tool}', f'{arm} arm')
        obj = self._obj(tool)
        pos, _ = self.w.pose(tool)      # utensils stand in fixed stands: their pose is the stand's
        c = np.array(obj.geometry['home_xy'] + [pos[2]])
        quat = quat_from_axes([0, 0, -1], [0, 1, 0])
        grasp = c + np.array([0, 0, -0.04])
        self._ok(self.m.move_arm_to_pose(arm, grasp + [0, 0, 0.08], quat), f'reach {tool}')
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
        self._ok(self.m.move_cartesian(arm, grasp, quat, step_m=0.01), f'approach {tool}')
        self.m.set_gripper(arm, self.w.cfg['robot']['gripper_closed'])
        tool_pt, _ = self.w.tool_pose(arm)
        real, _ = self.w.pose(tool)
        d = tool_pt - (real + np.array([0, 0, -0.04]))
        if math.hypot(d[0], d[1]) > 0.015 or abs(d[2]) > 0.04:
            self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
            raise StepFailed(f'missed the {tool} handle by {np.linalg.norm(d):.3f} m')
        self.w.attach(arm, tool)
        self._step(f'lift_{tool}', '')
        self._ok(self.m.move_cartesian(arm, grasp + [0, 0, 0.14], quat), f'lift {tool}')

    def return_utensil(self, arm: str, tool: str) -> None:
        """Put a utensil back in its stand and let go."""
        self._step(f'return_{tool}', '')
        obj = self.w.objects[tool]
        top = self.w.cfg['table']['height_m']
        above = np.array(obj.geometry['home_xy'] + [top + 0.004 + obj.geometry['length'] + 0.12])
        quat = quat_from_axes([0, 0, -1], [0, 1, 0])
        self._ok(self.m.move_cartesian(arm, above - [0, 0, 0.04], quat), f'carry {tool} to its stand')
        self._ok(self.m.move_cartesian(arm, above - [0, 0, 0.04 + 0.11], quat, step_m=0.01), f'lower {tool}')
        self.release(arm, retreat=[0, 0, 0.08])

    def _clear_of_the_table_z(self, held: str) -> float:
        """Tool height at which a bowl held by its rim passes over every container on the table: a sideways
        drive lower than that (from over the cookie sheet to the bin) swept the mixing bowl off its slot."""
        top = self.w.cfg['table']['height_m']
        tallest = max((o.geometry.get('height', 0.0) + o.geometry.get('flange_thickness', 0.0)
                       for o in self.w.objects.values()
                       if o.name != held and o.holder == 'table' and o.kind in CONTAINER_KINDS), default=0.0)
        return top + tallest + self.s.carry_clearance_m + self.w.objects[held].geometry['height']

    def _tilt(self, arm: str, angle: float, duration: float) -> None:
        q = self.m.arm_q(arm)
        goal = q.copy()
        goal[6] += angle
        old = self.m.speed
        self.m.speed = max(0.3, abs(angle) / max(duration, 1e-3))
        try:
            self._ok(self.m.execute_path(arm, [q, goal]), 'tilt')
        finally:
            self.m.speed = old

    def _shake(self, arm: str, n: int, amp: float = 0.25) -> None:
        q = self.m.arm_q(arm)
        path = [q]
        for _ in range(n):
            for s in (amp, -amp):
                qq = q.copy()
                qq[6] += s
                qq[5] += s * 0.3 if q[5] + s * 0.3 < 0 else 0
                path.append(qq)
        path.append(q)
        old = self.m.speed
        self.m.speed = 4.0
        try:
            self.m.execute_path(arm, path)
        finally:
            self.m.speed = old
