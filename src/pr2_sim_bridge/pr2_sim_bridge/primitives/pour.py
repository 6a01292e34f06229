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


#: how far a bowl is tipped to pour off a liquid that is not simulated (its food held back)
DRAIN_TILT_RAD = math.radians(60)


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
        side_step = abs(over[1] - self.w.base_xy[1]) > 0.3   # far to the side: step over with the base
        up[2] = max(up[2], over[2], self._clear_of_the_table_z(target) if side_step else 0.0)
        self._ok(self.m.move_cartesian(arm, up, tq), 'carry upright (rise)')
        if side_step:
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
        u, rg = self._rim_offset(arm, name)
        tp, tq = self.w.tool_pose(arm)
        drop = np.array([bp[0], bp[1], b.geometry['top_z'] + 0.12 + g['height']]) + u * rg
        rise = max(tp[2], drop[2], self._clear_of_the_table_z(name))
        self._ok(self.m.move_cartesian(arm, [tp[0], tp[1], rise], tq), 'rise')
        self._carry_base(arm, drop[1])
        r = self.m.move_cartesian(arm, drop, tq, step_m=0.03)
        if not r.ok:   # bin out of reach from here: put the bowl back on its slot instead
            self._set_back(arm, name)
            return
        self.release(arm, retreat=-u * 0.06)
        self.w.step(int(0.5 / self.w.dt))
        self.w.objects[name].holder = self.w.support_of(name)
        if self.w.objects[name].holder == 'discard_bin':
            self.w.freeze(name)

    def _rim_offset(self, arm: str, name: str):
        """(u, r): the horizontal unit vector from a held bowl's centre to the gripper, and the rim radius."""
        g = self.w.objects[name].geometry
        _, tq = self.w.tool_pose(arm)
        u = -quat_matrix(tq)[:, 0]
        u[2] = 0
        return u / np.linalg.norm(u), g['inner_radius'] + g['wall'] + g['flange_width'] * 0.5

    def _set_back(self, arm: str, name: str) -> None:
        """Put a held bowl back down on its table slot and let go."""
        g = self.w.objects[name].geometry
        u, rg = self._rim_offset(arm, name)
        tp, tq = self.w.tool_pose(arm)
        home = np.array(g['home_xy'] + [self.w.cfg['table']['height_m'] + g['height'] + 0.01]) + u * rg
        # carried back high: from over the bin (below the table top) a sideways drive swept the table's bowls
        rise = max(tp[2], home[2] + self.s.lift_height_m, self._clear_of_the_table_z(name))
        self._ok(self.m.move_cartesian(arm, [tp[0], tp[1], rise], tq), f'rise with {name}')
        self._carry_base(arm, g['home_xy'][1] + u[1] * rg)
        self._ok(self.m.move_cartesian(arm, home + [0, 0, 0.05], tq), f'carry {name} back to its slot')
        self._ok(self.m.move_cartesian(arm, home, tq), f'set down {name}')
        self.release(arm, retreat=-u * 0.06)
        self.w.step(int(0.5 / self.w.dt))
        self.w.move_dormant([name])    # its resting grains with it, where it settled
        self.w.objects[name].holder = self.w.support_of(name)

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
        """Drain a food: its bowl is tipped over the bin and set back on its slot, the food held back.

        The plan uses a drained food later (the executive's kitchen: drain prepares an ingredient that is still
        to be added), so nothing goes into the mixing bowl (drain was a pour into it: "Boil the leaves; drain."
        put the water in the dish). The liquid drained off (cooking water, a can's brine) is not simulated: the
        food's grains stay dormant in the tipped bowl, as behind a colander. A liquid ingredient itself ("drain
        the water") is poured off into the bin, and its empty bowl discarded.
        """
        if destination not in ('', 'discard_bin'):
            raise StepFailed(f"drain pours the liquid off into the bin, not into '{destination}'")
        src = self._obj(target, ('ingredient_bowl',))
        if src.holder != 'table':
            raise StepFailed(f"'{target}' is not on the table (it is in/on {src.holder})")
        n0 = sum(self.w.contents(target).values())
        if n0 == 0:
            raise StepFailed(f"'{target}' bowl is empty")
        grains, _ = self.w.particle_positions(src.ingredient or target)
        liquid = bool(grains) and all(pt.consistency == 'liquid' for pt in grains)
        angle = num_param(params, 'pouring_angle_max', math.radians(45))
        if not 0.0 < angle <= math.pi / 2:
            raise StepFailed(f'pouring_angle_max {angle} rad outside (0, pi/2]')
        self._plan_steps(8)
        self._step('perceive', target)
        self.perceive([target])
        arm = 'r' if self._perceived(target)[1] < 0 else 'l'
        self._drive_for_arm(arm, self._perceived(target)[1], self._perceived(target)[0])
        clock = self.grasp_bowl(arm, target, str(params.get('grasp_orientation', '6')))
        self._step('lift', f'{self.s.lift_height_m:.2f} m')
        tp, tq = self.w.tool_pose(arm)
        self._ok(self.m.move_cartesian(arm, tp + [0, 0, self.s.lift_height_m], tq), 'lift')
        self._home_base()
        self._step('carry_to_bin', '')
        b = self.w.objects['discard_bin']
        bp, _ = self.w.pose('discard_bin')
        u, rg = self._rim_offset(arm, target)
        over = np.array([bp[0], bp[1], b.geometry['top_z'] + self.s.carry_clearance_m + 0.12
                         + src.geometry['height']]) + u * rg
        tp, tq = self.w.tool_pose(arm)
        self._ok(self.m.move_cartesian(arm, [tp[0], tp[1], max(tp[2], over[2], self._clear_of_the_table_z(target))],
                                       tq), 'rise')
        self._carry_base(arm, over[1])
        self._ok(self.m.move_cartesian(arm, over, tq, step_m=0.03), 'carry over the bin')
        tilt = math.pi / 2 + angle if liquid else DRAIN_TILT_RAD
        self._step('drain', f'tilt {math.degrees(tilt):.0f} deg' + ('' if liquid else ', the food held back'))
        if liquid:
            self.w.wake(target)
        self._tilt(arm, tilt, 1.0)
        if liquid:
            self.w.step(int(1.0 / self.w.dt))
            self._shake(arm, 3)
        self._tilt(arm, -tilt, 0.8)
        if liquid:
            self.w.step(int(0.5 / self.w.dt))
            self.w.sleep()
            n1 = sum(self.w.contents(target).values())
            self._step('discard_bowl', 'into the bin')
            self._discard(arm, target, clock)
            src.state = 'empty'
        else:
            self._step('set_back', 'on its slot')
            self._set_back(arm, target)
            n1 = sum(self.w.contents(target).values())
        self._step('home', '')
        self._home_arm(arm)
        data = {'kept': n1 / n0, 'liquid': liquid, 'grasp': clock, 'arm': arm}
        if liquid:
            detail = f'{n0 - n1}/{n0} particles of {target} poured off into the bin'
            return n1 <= 0.1 * n0, detail if n1 <= 0.1 * n0 else f'{target} not drained: {detail}', data
        holder = self.w.objects[target].holder
        detail = f'{target} drained over the bin, {n1}/{n0} particles kept, bowl back on the {holder}'
        if n1 < n0 or holder != 'table':
            return False, f'{target} not kept: {detail}', data
        return True, detail, data
