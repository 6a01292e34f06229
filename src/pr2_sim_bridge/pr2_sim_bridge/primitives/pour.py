"""Pouring a bowl into another container (pour, and its variants sprinkle and drain).

Pouring angle: the AKG angle (1-45 degrees for liquids) is read as the lip angle below the horizontal,
so the bowl is rolled to 90 deg + angle from upright (e.g. 45 deg -> 135 deg tilt).
"""
from __future__ import annotations

import math

import numpy as np

from ..motion import quat_matrix
from .base import CLOCK_DIR, StepFailed, num_param
from .handling import Handling


class PourPrimitives(Handling):
    """pour, sprinkle, drain."""

    def _p_pour(self, name, target, destination, params):
        destination = destination or 'mixing_bowl'
        src = self._obj(target, ('ingredient_bowl', 'mixing_bowl'))
        self._obj(destination, ('mixing_bowl', 'ingredient_bowl', 'cookie_sheet'))
        if src.holder not in ('table',):
            raise StepFailed(f"'{target}' is not on the table (it is in/on {src.holder})")
        n0 = sum(self.w.contents(target).values())
        if n0 == 0:
            raise StepFailed(f"'{target}' bowl is empty")
        dest_before = self.w.contents(destination).get(src.ingredient or target, 0)
        angle = num_param(params, 'pouring_angle_max', self.s.default_pouring_angle_rad)
        if not 0.0 < angle <= math.pi / 2:
            raise StepFailed(f'pouring_angle_max {angle} rad outside (0, pi/2]')
        duration = num_param(params, 'pouring_duration', self.s.default_pouring_duration_s)
        start = str(params.get('grasp_orientation', '6')).replace("o'clock", '').strip()
        self._plan_steps(10)
        self._step('perceive', f'{target}, {destination}')
        self.perceive([target])
        arm = 'r' if self._perceived(target)[1] < 0 else 'l'
        self._drive_for_arm(arm, self._perceived(target)[1], self._perceived(target)[0])
        clock = self.grasp_bowl(arm, target, start)
        # the grains ride along dormant while the bowl is carried upright; they fall only when tilted
        self._step('lift', f'{self.s.lift_height_m:.2f} m')
        tp, tq = self.w.tool_pose(arm)
        self._ok(self.m.move_cartesian(arm, tp + [0, 0, self.s.lift_height_m], tq), 'lift')
        self._home_base()
        dest = self.w.objects[destination]
        self.perceive([destination])
        dc = self._perceived(destination)
        self._step('move_upright', f'over {destination}')
        g = src.geometry
        rim = dc[2] + dest.geometry.get('height', dest.geometry.get('rim_height', 0.02))
        rg = g['inner_radius'] + g['wall'] + g['flange_width'] * 0.5
        u = np.array([*CLOCK_DIR[clock], 0.0])
        # rolling about the gripper axis a (= -u) opens the mouth towards a x z: aim the stream at the
        # destination's centre by holding the bowl a little to the other side
        mouth = np.cross(-u, [0.0, 0.0, 1.0])
        over = np.array([dc[0], dc[1], rim + self.s.carry_clearance_m + g['height']]) + u * rg \
            - mouth * self.s.pour_aim_offset_m
        tp, tq = self.w.tool_pose(arm)
        up = tp.copy()
        up[2] = max(up[2], over[2])
        self._ok(self.m.move_cartesian(arm, up, tq), 'carry upright (rise)')
        if abs(over[1] - self.w.base_xy[1]) > 0.3:   # far to the side: step over with the base
            self._carry_base(arm, over[1])
        self._ok(self.m.move_cartesian(arm, over, tq), 'carry upright')
        tilt = math.pi / 2 + angle
        self._step('pour', f'tilt {math.degrees(tilt):.0f} deg')
        self.w.wake(target)
        self.w.wake(destination)
        self._tilt(arm, tilt, max(0.5, duration * 0.6))
        self.w.step(int(max(0.3, duration * 0.4) / self.w.dt))
        self._step('shake', '3 shakes')
        self._shake(arm, 3)
        self._tilt(arm, -tilt, 0.8)
        self.w.step(int(0.6 / self.w.dt))
        moved = self.w.contents(destination).get(src.ingredient or target, 0) - dest_before
        frac = moved / max(1, n0)
        self.metrics['pour_transfer'].append(frac)
        self.w.sleep()            # what is poured stays where it landed: no physics for it from here
        self._step('discard_bowl', 'into the bin')
        self._discard(arm, target, clock)
        self._step('home', '')
        self._home_arm(arm)
        src.state = 'empty'
        if moved and dest.state == 'mixed':   # an addition: the bowl is mixed again only by the next mix
            dest.state = ''
        detail = f'{moved}/{n0} particles of {target} into {destination} ({frac * 100:.1f}%), ' \
                 f'grasp at {clock} o\'clock, {arm} arm, bowl now in {self.w.objects[target].holder}'
        data = {'transfer': frac, 'grasp': clock, 'arm': arm}
        if frac < self.s.min_pour_transfer:
            return False, f'only {frac * 100:.0f}% of {target} reached {destination}: {detail}', data
        return True, detail, data

    def _discard(self, arm: str, name: str, clock: str) -> None:
        """Drop the (empty) bowl into the discard bin."""
        b = self.w.objects['discard_bin']
        bp, _ = self.w.pose('discard_bin')
        g = self.w.objects[name].geometry
        rg = g['inner_radius'] + g['wall'] + g['flange_width'] * 0.5
        tp, tq = self.w.tool_pose(arm)
        u = -quat_matrix(tq)[:, 0]
        u[2] = 0
        u /= np.linalg.norm(u)
        drop = np.array([bp[0], bp[1], b.geometry['top_z'] + 0.12 + g['height']]) + u * rg
        self._ok(self.m.move_cartesian(arm, [tp[0], tp[1], max(tp[2], drop[2])], tq), 'rise')
        self._carry_base(arm, drop[1])
        r = self.m.move_cartesian(arm, drop, tq, step_m=0.03)
        if not r.ok:   # bin out of reach from here: put the bowl back on its slot instead
            self._carry_base(arm, g['home_xy'][1] + u[1] * rg)
            home = np.array(g['home_xy'] + [self.w.cfg['table']['height_m'] + g['height'] + 0.01]) + u * rg
            self._ok(self.m.move_cartesian(arm, home + [0, 0, 0.05], tq), 'return empty bowl')
            self._ok(self.m.move_cartesian(arm, home, tq), 'set down empty bowl')
        self.release(arm, retreat=-u * 0.06)
        self.w.step(int(0.5 / self.w.dt))
        self.w.objects[name].holder = self.w.support_of(name)
        if self.w.objects[name].holder == 'discard_bin':
            self.w.freeze(name)

    def _p_sprinkle(self, name, target, destination, params):
        destination = destination or 'cookie_sheet'
        p2 = dict(params)
        p2.setdefault('pouring_angle_max', 0.35)
        p2.setdefault('pouring_duration', 1.0)
        ok, detail, data = self._p_pour('pour', target, destination, p2)
        moved = data.get('transfer', 0.0)
        if moved > 0:
            return True, 'sprinkled: ' + detail.split(': ', 1)[-1], data
        return False, f'nothing sprinkled onto {destination}: {detail}', data

    def _p_drain(self, name, target, destination, params):
        destination = destination or 'mixing_bowl'
        p2 = dict(params)
        p2.setdefault('pouring_angle_max', 0.7854)
        return self._p_pour('pour', target, destination, p2)
