"""Mixing a bowl's contents with the spatula, checked by the mixing index of the particles."""
from __future__ import annotations

import math

import numpy as np

from ..mixing import blade_face_on, stir_path, turns_each_way
from ..motion import quat_from_axes, quat_matrix
from .base import StepFailed, num_param
from .handling import Handling


def blade_quat(yaw: float) -> np.ndarray:
    """Gripper quaternion of the spatula held blade down, turned by ``yaw`` about the vertical (yaw 0: the
    grasp from the stand, blade face normal along world +y)."""
    return quat_from_axes([0, 0, -1], [-math.sin(yaw), math.cos(yaw), 0])


class MixPrimitives(Handling):
    """mix."""

    def _p_mix(self, name, target, destination, params):
        target = target or 'mixing_bowl'
        bowl = self._obj(target, ('mixing_bowl', 'ingredient_bowl'))
        n0 = sum(self.w.contents(target).values())
        if n0 == 0:
            raise StepFailed(f"nothing to mix in '{target}'")
        frac = num_param(params, 'radius_fraction_max', self.s.default_radius_fraction)
        if not 0.05 <= frac <= 0.95:
            raise StepFailed(f'radius_fraction_max {frac} outside [0.05, 0.95]')
        reps = int(num_param(params, 'repetitions', self.s.default_repetitions))
        if not 1 <= reps <= 50:
            raise StepFailed(f'repetitions {reps} outside [1, 50]')
        motion = str(params.get('motion', 'circular')).lower()
        self._plan_steps(10)
        self._home_base()
        self._step('perceive', target)
        self.perceive([target])
        c = self._perceived(target)
        self.grasp_bowl('l', target, str(params.get('grasp_orientation', '9')))
        self.grasp_utensil('r', 'spatula')
        self.w.wake(target)
        index_before = self.w.mixing_index(target)
        ids, pts0 = self.w.particle_positions()
        g = bowl.geometry
        sp = self.w.objects['spatula'].geometry
        hang = sp['length'] - 0.04          # blade tip below the tool point
        quat = quat_from_axes([0, 0, -1], [0, 1, 0])
        top = c[2]
        above = np.array([c[0], c[1], top + g['height'] + 0.03 + hang])
        self._step('spatula_over_bowl', '')
        self._ok(self.m.move_cartesian(self.arm_spatula(), above, quat), 'spatula over the bowl')
        depth = np.array([c[0], c[1], top + g['floor'] + 0.012 + hang])
        self._step('plunge', '')
        self._ok(self.m.move_cartesian('r', depth, quat, step_m=0.01), 'plunge spatula')
        # the blade's centre runs at frac of the bowl's radius, as the AKG's radius fractions mean the tool's
        # path; its outer edge stays a few mm off the wall. (Running its outer edge at frac left the ring by
        # the wall, half the floor, unstirred: the first pour's grains stayed there and a mix levelled off
        # near 0.7 however long it stirred.)
        rho = min(frac * g['inner_radius'], g['inner_radius'] - sp['blade'][0] / 2 - self.s.mix_wall_clearance_m)
        rho = max(0.01, rho)
        self._step(f'mix_{motion}', f'{reps} x radius {rho:.3f} m ({frac:.2f} of the bowl radius)')
        mc = self.w.cfg.get('mixing', {})
        blade = str(mc.get('blade_yaw', 'fixed'))
        offs, yaws = stir_path(rho, reps, motion, blade=blade, alternate=bool(mc.get('alternate', True)),
                               radii=mc.get('radii', [1.0]), orbit_small=float(mc.get('orbit_small', 0.5)),
                               orbit_circles=float(mc.get('orbit_circles', 1.5)))
        way = [(depth + np.array([o[0], o[1], 0.0]), blade_quat(y)) for o, y in zip(offs, yaws)]
        # move out to where the path starts (angle 0, where the tangent's yaw is 0 too)
        self._ok(self.m.move_cartesian('r', depth + np.array([rho, 0.0, 0.0]), blade_quat(0.0), step_m=0.01),
                 'spatula to the circle')
        tips, faces = [], []
        def record(_w=None):
            sp_pos, sp_q = self.w.pose('spatula')
            tips.append(sp_pos - np.array([0, 0, sp['length']]))
            faces.append(quat_matrix(sp_q)[:, 1])      # the blade's thin axis: its face normal
        self.m.step_cb = record
        threshold = float(mc.get('threshold', 0.85))
        extra = 0
        try:
            self._ok(self.m.follow_poses('r', way), f'{motion} mixing')
            index_after = self.w.mixing_index(target)
            # a cook looks and stirs on while it is not mixed yet
            while not index_after.passed(threshold) and extra < int(mc.get('max_extra_rounds', 0)):
                extra += 1
                self._step(f'mix_{motion}_more', f'index {index_after.value:.2f} < {threshold:.2f}')
                self._ok(self.m.follow_poses('r', way), f'{motion} mixing (round {extra + 1})')
                index_after = self.w.mixing_index(target)
        finally:
            self.m.step_cb = None
        self._step('lift_spatula', '')
        self._ok(self.m.move_cartesian('r', above, way[-1][1]), 'lift spatula')
        self.w.step(int(0.3 / self.w.dt))
        self.w.sleep()            # the batter rests: it rides in the held bowl until it is set down
        self.return_utensil('r', 'spatula')
        self._step('release_bowl', '')
        tp, tq = self.w.tool_pose('l')
        self.release('l', retreat=-quat_matrix(tq)[:, 0] * 0.06)
        self._home_arm('r')
        self._home_arm('l')
        # world checks: containment, how much the batter moved, where the spatula went
        after = self.w.contents(target)
        n1 = sum(after.values())
        contain = n1 / n0
        _, pts1 = self.w.particle_positions()
        moved = float(np.mean(np.linalg.norm(pts1 - pts0, axis=1) > 0.01)) if len(pts0) == len(pts1) else 0.0
        tips = np.array(tips) if tips else np.zeros((0, 3))
        inside = float(np.mean(self.w.inside_bowl(target, tips))) if len(tips) else 0.0
        face_on = blade_face_on(tips, faces)
        ccw, cw = turns_each_way(tips, c)
        self.metrics['mix_containment'].append(contain)
        mixed = index_after.passed(threshold)
        if mixed:
            bowl.state = 'mixed'
            sel, pts = self.w.particle_positions()
            for pt, in_bowl in zip(sel, self.w.inside_bowl(target, pts)):
                if in_bowl:
                    pt.state = 'mixed'   # sticky batter from now on (set when it is woken); keeps its colour
                    if pt.active:
                        self.w.set_batter_dynamics(pt)
        # a mix that did not pass leaves the grains as they were: had they turned into sticky batter, each
        # retry would find the sugar stuck where the failed mix left it and mix less than the one before

        def fmt(ix):
            return '-' if ix.value is None else f'{ix.value:.2f}'
        detail = f'{motion} x{reps}' + (f' + {extra} rounds' if extra else '') + \
                 f' at {frac:.2f} of the radius; mixing index {fmt(index_before)} -> ' \
                 f'{fmt(index_after)} (mixed at {threshold:.2f}); {n1}/{n0} particles stayed in {target} ' \
                 f'({contain * 100:.1f}%), {moved * 100:.0f}% of the grains moved, spatula tip inside the bowl ' \
                 f'{inside * 100:.0f}% of the time, {ccw:.1f} turns anticlockwise and {cw:.1f} clockwise, ' \
                 f'blade face-on {face_on:.2f}'
        data = {'containment': contain, 'moved_fraction': moved, 'tip_inside': inside, 'blade_face_on': face_on,
                'path_radius_m': rho,
                'turns_anticlockwise': ccw, 'turns_clockwise': cw,
                'mixing_index_before': index_before.value, 'mixing_index_after': index_after.value,
                'mixing_index_per_ingredient': index_after.per_ingredient,
                'mixing_threshold': threshold, 'extra_rounds': extra}
        if contain < self.s.min_mix_containment:
            return False, f'spilled while mixing: {detail}', data
        if inside < 0.9:
            return False, f'spatula left the bowl while mixing: {detail}', data
        if not mixed:
            return False, f'not mixed: {detail}', data
        return True, detail, data

    def arm_spatula(self) -> str:
        """Arm that holds the spatula."""
        return 'r'
