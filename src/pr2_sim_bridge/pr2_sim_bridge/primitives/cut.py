"""Cutting a solid ingredient on the board with the knife (cut, slice, dice, halve, ...)."""
from __future__ import annotations

import numpy as np

from ..motion import quat_from_axes
from .base import StepFailed, num_param
from .handling import Handling


class CutPrimitives(Handling):
    """cut and its variants (CUT_PRIMITIVES): one body, the cut count and spacing differ."""

    def _p_cut(self, name, target, destination, params):
        obj = self._obj(target, ('solid_ingredient',))
        default_cuts = {'halve': 1, 'quarter': 3, 'slice': 4, 'cut': 2, 'dice': 4, 'julienne': 5,
                        'chop': 4, 'mince': 6}[name]
        reps = int(num_param(params, 'repetitions', default_cuts))
        if not 1 <= reps <= 12:
            raise StepFailed(f'repetitions {reps} outside [1, 12]')
        tool = str(params.get('tool', 'knife')).lower()
        if tool not in ('knife', ''):
            raise StepFailed(f"no '{tool}' in the kitchen (only a knife cuts)")
        position = str(params.get('position', 'slicing_position'))
        self._plan_steps(5 + reps)
        board = self.w.objects['cutting_board']
        by = board.geometry.get('home_xy', None)
        bpos, _ = self.w.pose('cutting_board')
        arm = 'l'
        self._drive_for_arm(arm, (bpos[1] + self.w.objects['knife'].geometry['home_xy'][1]) / 2)
        self._step('perceive', target)
        self.m.point_head(bpos)
        cap = self.cam.capture()
        # the ingredient: points above the board top, around the board
        top = board.geometry['top_z']
        pts = cap['points_world']
        # only around the target's place: the other solids of the board lie beside it in y
        ty = obj.geometry.get('home_xy', [bpos[0], bpos[1]])[1]
        half_y = obj.geometry['size'][1] / 2 + 0.012
        m = (np.abs(pts[:, 0] - bpos[0]) < board.geometry['size'][0] / 2) & \
            (np.abs(pts[:, 1] - ty) < half_y) & (pts[:, 2] > top + 0.005)
        if np.count_nonzero(m) < 20:
            raise StepFailed(f"perception: nothing to cut on the cutting board")
        q = pts[m]
        lo, hi = q.min(axis=0), q.max(axis=0)
        centre = (lo + hi) / 2
        self.grasp_utensil(arm, 'knife')
        kn = self.w.objects['knife'].geometry
        hang = kn['length'] - 0.04
        quat = quat_from_axes([0, 0, -1], [0, 1, 0])   # blade plane = x-z: cuts across x
        # cut positions along x (the long side), evenly spaced
        xs = [lo[0] + (hi[0] - lo[0]) * (k + 1) / (reps + 1) for k in range(reps)]
        if name == 'quarter':
            xs = [lo[0] + (hi[0] - lo[0]) * f for f in (0.25, 0.5, 0.75)][:reps]
        pieces_before = len(obj.geometry['pieces'])
        cuts = 0
        for k, x in enumerate(xs):
            self._step(f'cut_{k + 1}', f'x = {x:.3f} m ({position})')
            above = np.array([x, centre[1], hi[2] + 0.03 + hang])
            self._ok(self.m.move_cartesian(arm, above, quat), 'knife over the cut')
            down = np.array([x, centre[1], top + 0.002 + hang])
            self._ok(self.m.move_cartesian(arm, down, quat, step_m=0.01), 'cut stroke')
            blade_tip = self.w.pose('knife')[0][2] - kn['length']
            if blade_tip <= top + 0.008:
                cuts += self.w.split_solid(target, x)
            self._ok(self.m.move_cartesian(arm, above, quat), 'knife up')
        self.return_utensil(arm, 'knife')
        self._home_arm(arm)
        pieces = len(obj.geometry['pieces'])
        obj.state = f'{name}d' if not name.endswith('e') else f'{name}d'
        detail = f'{cuts} cuts at {position}, {pieces} pieces (was {pieces_before})'
        if pieces < pieces_before + reps:
            return False, f'cutting failed: {detail}', {'pieces': pieces}
        return True, detail, {'pieces': pieces}
