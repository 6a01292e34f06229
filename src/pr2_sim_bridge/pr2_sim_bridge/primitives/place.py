"""Laying out the kitchen (mise en place) and setting a bowl down somewhere else (place)."""
from __future__ import annotations

import numpy as np

from ..world import normalize_name
from .base import CLOCK_DIR, StepFailed
from .handling import Handling


class PlacePrimitives(Handling):
    """mise_en_place, place."""

    def _p_mise_en_place(self, name, target, destination, params):
        ingredients = []
        for k, v in params.items():
            if k in ('ingredient', 'ingredients') or (k.startswith('ingredient_') and not k.startswith('ingredients')):
                for item in (v if isinstance(v, (list, tuple)) else str(v).split(',')):
                    ingredients.append(normalize_name(str(item)))
        ingredients = [i for i in dict.fromkeys(ingredients) if i]
        if target and target not in ingredients:
            ingredients.insert(0, target)
        if not ingredients:
            raise StepFailed('mise_en_place needs at least one ingredient parameter')
        slots = int(self.w.cfg['ingredient_grid']['rows']) * int(self.w.cfg['ingredient_grid']['cols'])
        # consistency_<name> may use the raw name ("brown sugar") or the world name ("brown_sugar")
        for k in list(params):
            if k.startswith('consistency_'):
                params['consistency_' + normalize_name(k[len('consistency_'):])] = params[k]
        bowls = [i for i in ingredients if params.get(f'consistency_{i}', 'powder') != 'solid']
        solids = [i for i in ingredients if i not in bowls]
        board_slots = len(self.w.cfg['solid_ingredient'].get('board_offsets_y_m', [0.0]))
        if len(solids) > board_slots:
            raise StepFailed(f'{len(solids)} solid ingredients do not fit the {board_slots} places '
                             'on the cutting board')
        self._plan_steps(3)
        self._step('reset_kitchen', 'mixing bowl, sheet, oven')
        self.w.reset()
        self.m.reset_planner()   # the checker mirrors the new bodies
        self.metrics = {k: [] for k in self.metrics}
        self._step('lay_out_bowls', ', '.join(ingredients))
        for k, ing in enumerate(solids):
            self.w.add_solid_ingredient(ing, k)
        # more bowls than slots: the rest wait off the table, set out as pours free their slots (_restock)
        waiting = bowls[slots:]
        bowls = bowls[:slots]
        for slot, ing in enumerate(bowls):
            self.w.add_ingredient_bowl(ing, slot, consistency=str(params.get(f'consistency_{ing}', 'powder')))
        self.w.pantry = [(ing, str(params.get(f'consistency_{ing}', 'powder'))) for ing in waiting]
        for ing in bowls:
            self.w.wake(ing)
        self.w.step(int(0.4 / self.w.dt))
        self.w.sleep()
        self.initial_counts = {ing: sum(self.w.contents(ing).values()) for ing in bowls}
        self._step('perceive_table', 'tabletop segmentation')
        names = bowls + ['mixing_bowl', 'cookie_sheet']
        errors = {}
        right = [n for n in names if self.w.objects[n].geometry['home_xy'][1] < -0.1]
        left = [n for n in names if n not in right]
        for group in (right, left):
            for k in range(0, len(group), 4):
                chunk = group[k:k + 4]
                if chunk:
                    errors.update(self.perceive(chunk))
        bad = {n: e for n, e in errors.items() if e > self.s.bowl_error_target_m}
        detail = f'{len(bowls)} bowls, {sum(self.initial_counts.values())} particles; perception error ' \
                 f'max {max(errors.values()) * 100:.2f} cm'
        if waiting:
            detail += f'; {len(waiting)} more wait off the table for a slot ({", ".join(waiting)})'
        data = {'perception_error_m': errors, 'particles': self.initial_counts, 'waiting': waiting}
        if bad:
            detail += f' (above {self.s.bowl_error_target_m * 100:.0f} cm: {sorted(bad)})'
        return True, detail, data

    def _p_place(self, name, target, destination, params):
        obj = self._obj(target)
        if obj.kind == 'cookie_sheet' and destination == 'oven':
            raise StepFailed("place(cookie_sheet, oven) is part of 'bake'")
        if obj.kind not in ('ingredient_bowl', 'mixing_bowl'):
            raise StepFailed(f"cannot place a {obj.kind} (only bowls)")
        dest = self._obj(destination or 'table')
        if dest.kind not in ('table', 'cutting_board', 'cookie_sheet'):
            raise StepFailed(f"cannot place things on a {dest.kind}")
        self._plan_steps(6)
        self._step('perceive', target)
        self.perceive([target])
        c = self._perceived(target)
        arm = 'r' if c[1] < 0 else 'l'
        self._drive_for_arm(arm, c[1])
        clock = self.grasp_bowl(arm, target, str(params.get('grasp_orientation', '6')))
        self.w.wake(target)
        self._step('lift', '')
        tp, tq = self.w.tool_pose(arm)
        self._ok(self.m.move_cartesian(arm, tp + [0, 0, self.s.lift_height_m], tq), 'lift')
        g = obj.geometry
        rg = g['inner_radius'] + g['wall'] + g['flange_width'] * 0.5
        u = np.array([*CLOCK_DIR[clock], 0.0])
        if dest.kind == 'table':
            xy = np.array(g['home_xy'])
            ztop = self.w.cfg['table']['height_m']
        else:
            dpos, _ = self.w.pose(destination)
            xy = dpos[:2]
            ztop = dest.geometry.get('top_z', dpos[2] + 0.01)
        goal = np.array([xy[0], xy[1], ztop + g['height'] + 0.005]) + u * rg
        self._step('carry', f'to {destination or "table"}')
        tp, tq = self.w.tool_pose(arm)
        self._ok(self.m.move_cartesian(arm, [tp[0], tp[1], max(tp[2], goal[2] + 0.06)], tq), 'rise')
        self._carry_base(arm, goal[1])
        self._ok(self.m.move_cartesian(arm, goal + [0, 0, 0.06], tq), 'carry')
        self._ok(self.m.move_cartesian(arm, goal, tq, step_m=0.01), 'set down')
        self.release(arm, retreat=u * 0.06)
        self._home_arm(arm)
        self._home_base()
        self.w.step(int(0.3 / self.w.dt))
        pos, _ = self.w.pose(target)
        err = float(np.linalg.norm(pos[:2] - xy))
        obj.holder = self.w.support_of(target)
        obj.perceived_pose = None
        if err > 0.03:
            return False, f'{target} ended {err:.3f} m from the goal', {'error_m': err}
        return True, f'{target} placed on {destination or "table"} ({err * 100:.1f} cm from the goal)', {'error_m': err}
