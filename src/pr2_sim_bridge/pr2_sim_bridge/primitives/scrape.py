"""Spatula work over the cookie sheet: scraping the batter out of the bowl onto it, greasing it."""
from __future__ import annotations

import math

import numpy as np

from ..motion import quat_from_axes, quat_matrix
from .base import CLOCK_DIR, StepFailed
from .handling import Handling


class ScrapePrimitives(Handling):
    """scrape, grease."""

    def _p_scrape(self, name, target, destination, params):
        target = target or 'mixing_bowl'
        destination = destination or 'cookie_sheet'
        self._obj(target, ('mixing_bowl', 'ingredient_bowl'))
        self._obj(destination, ('cookie_sheet',))
        n0 = sum(self.w.contents(target).values())
        if n0 == 0:
            raise StepFailed(f"nothing to scrape out of '{target}'")
        before = sum(self.w.contents(destination).values())
        self._plan_steps(10)
        self._home_base()
        self._step('perceive', f'{target}, {destination}')
        self.perceive([target, destination])
        arm = 'l'
        clock = self.grasp_bowl(arm, target, str(params.get('grasp_orientation', '6')))
        self.w.wake(target)
        self.w.wake(destination)
        self._step('lift', '')
        tp, tq = self.w.tool_pose(arm)
        self._ok(self.m.move_cartesian(arm, tp + [0, 0, self.s.lift_height_m], tq), 'lift')
        sc = self._perceived(destination)
        g = self.w.objects[target].geometry
        rg = g['inner_radius'] + g['wall'] + g['flange_width'] * 0.5
        u = np.array([*CLOCK_DIR[clock], 0.0])
        over = np.array([sc[0], sc[1], sc[2] + 0.06 + g['height']]) + u * rg
        self._step('move_upright', f'over {destination}')
        self._carry_base(arm, over[1])
        tp, tq = self.w.tool_pose(arm)
        up = tp.copy()
        up[2] = max(up[2], over[2])
        self._ok(self.m.move_cartesian(arm, up, tq), 'carry (rise)')
        self._ok(self.m.move_cartesian(arm, over, tq), 'carry over the sheet')
        self._step('pour_out', 'invert the bowl')
        tilt = math.radians(self.s.scrape_tilt_deg)
        self._tilt(arm, tilt, 1.0)
        self.w.step(int(0.5 / self.w.dt))
        self._step('scrape_shake', 'dislodge what sticks')
        self._shake(arm, self.s.scrape_shakes, amp=0.4)
        self.w.step(int(0.3 / self.w.dt))
        self._tilt(arm, -tilt, 0.8)
        after_pour = sum(self.w.contents(destination).values()) - before
        self.w.sleep(destination)   # the heap on the sheet has settled: it rests while the bowl goes back
        self._step('set_bowl_down', '')
        home = np.array(g['home_xy'] + [self.w.cfg['table']['height_m'] + g['height'] + 0.03]) + u * rg
        tp, tq = self.w.tool_pose(arm)
        self._ok(self.m.move_cartesian(arm, [tp[0], tp[1], home[2] + 0.08], tq), 'rise')
        self._carry_base(arm, home[1])
        self._ok(self.m.move_cartesian(arm, home + [0, 0, 0.05], tq), 'bowl back over its place')
        self._ok(self.m.move_cartesian(arm, home, tq, step_m=0.01), 'bowl down')
        self.release(arm, retreat=u * 0.06)
        self._home_arm(arm)
        self._home_base()
        # press the batter flat with the spatula (one large flat cookie)
        self.grasp_utensil('r', 'spatula')
        self._drive_for_arm('r', sc[1])
        self.w.wake(destination)    # the blade pushes the heap
        self._step('press_flat', 'spatula passes over the sheet')
        sp = self.w.objects['spatula'].geometry
        hang = sp['length'] - 0.04
        quat = quat_from_axes([math.sin(0.25), 0, -math.cos(0.25)], [0, 1, 0])   # pitched: no wrist singularity
        sg = self.w.objects[destination].geometry
        # flatten the top of the heap, well inside the rim (pushing grains over the edge is a spill)
        z = sc[2] + sg['thickness'] + 0.03 + hang
        lanes = [sc[1] - sg['size'][1] * 0.18, sc[1] + sg['size'][1] * 0.18]
        xs = [sc[0] - sg['size'][0] * 0.22, sc[0] + sg['size'][0] * 0.22]
        self._ok(self.m.move_cartesian('r', [xs[0], lanes[0], z + 0.06], quat), 'spatula over the sheet')
        way = []
        for k, y in enumerate(lanes):
            a, b = (xs if k % 2 == 0 else xs[::-1])
            way += [(np.array([a, y, z]), quat), (np.array([b, y, z]), quat)]
        r = self.m.follow_poses('r', way)
        self._ok(self.m.move_cartesian('r', self.w.tool_pose('r')[0] + [0, 0, 0.08], quat), 'lift spatula')
        self.w.step(int(0.3 / self.w.dt))
        self.w.sleep(destination)   # pressed flat: it rests while the spatula goes back
        self._home_base()
        self.return_utensil('r', 'spatula')
        self._home_arm('r')
        self.w.step(int(0.3 / self.w.dt))
        moved = sum(self.w.contents(destination).values()) - before
        frac = moved / n0
        self.metrics['scrape_transfer'].append(frac)
        self.w.objects[destination].state = 'filled'
        detail = f'{moved}/{n0} particles from {target} onto {destination} ({frac * 100:.1f}%; ' \
                 f'{after_pour} right after turning the bowl over)' + \
            ('' if r.ok else f'; pressing incomplete: {r.reason}')
        if frac < self.s.min_scrape_transfer:
            return False, f'only {frac * 100:.0f}% reached the sheet: {detail}', {'transfer': frac}
        return True, detail, {'transfer': frac}

    def _p_grease(self, name, target, destination, params):
        target = target or 'cookie_sheet'
        self._obj(target, ('cookie_sheet',))
        self._plan_steps(5)
        self._home_base()
        self._step('perceive', target)
        self.perceive([target])
        sc = self._perceived(target)
        self.grasp_utensil('r', 'spatula')
        self._drive_for_arm('r', sc[1])
        sp = self.w.objects['spatula'].geometry
        hang = sp['length'] - 0.04
        quat = quat_from_axes([math.sin(0.25), 0, -math.cos(0.25)], [0, 1, 0])   # pitched: no wrist singularity
        sg = self.w.objects[target].geometry
        z = sc[2] + sg['thickness'] + 0.004 + hang
        self._step('spread_grease', 'three lanes')
        lanes = [sc[1] + sg['size'][1] * f for f in (-0.3, 0.0, 0.3)]
        xs = [sc[0] - sg['size'][0] * 0.35, sc[0] + sg['size'][0] * 0.35]
        self._ok(self.m.move_cartesian('r', [xs[0], lanes[0], z + 0.06], quat), 'spatula over the sheet')
        way = []
        for k, y in enumerate(lanes):
            a, b = (xs if k % 2 == 0 else xs[::-1])
            way += [(np.array([a, y, z]), quat), (np.array([b, y, z]), quat)]
        tips = []
        self.m.step_cb = lambda: tips.append(self.w.pose('spatula')[0] - [0, 0, sp['length']])
        try:
            r = self.m.follow_poses('r', way)
        finally:
            self.m.step_cb = None
        self._ok(self.m.move_cartesian('r', self.w.tool_pose('r')[0] + [0, 0, 0.08], quat), 'lift spatula')
        self.w.step(int(0.3 / self.w.dt))
        self.w.sleep(destination)   # pressed flat: it rests while the spatula goes back
        self._home_base()
        self.return_utensil('r', 'spatula')
        self._home_arm('r')
        tips = np.array(tips) if tips else np.zeros((0, 3))
        on = self.w.inside_bowl(target, tips) if len(tips) else np.zeros(0, bool)
        covered = 0.0
        if on.any():   # share of the sheet within half a blade width of the blade's path
            spos, sorn = self.w.pose(target)
            local = (tips[on][::3] - spos) @ quat_matrix(sorn)
            gx, gy = np.meshgrid(np.arange(-sg['size'][0] / 2, sg['size'][0] / 2, 0.01) + 0.005,
                                 np.arange(-sg['size'][1] / 2, sg['size'][1] / 2, 0.01) + 0.005)
            cells = np.column_stack([gx.ravel(), gy.ravel()])
            d = np.min(np.linalg.norm(cells[:, None, :] - local[None, :, :2], axis=2), axis=1)
            covered = float(np.mean(d <= sp['blade'][0] / 2 + 0.005))
        self.w.objects[target].state = 'greased'
        detail = f'spatula covered ~{covered * 100:.0f}% of {target}' + ('' if r.ok else f' ({r.reason})')
        if covered < 0.5:
            return False, f'greasing incomplete: {detail}', {'coverage': covered}
        return True, detail, {'coverage': covered}
