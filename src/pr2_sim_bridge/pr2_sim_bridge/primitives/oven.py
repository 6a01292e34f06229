"""Time and temperature: preheat and bake in the oven, cool on the rack, refrigerate, wait."""
from __future__ import annotations

import math

from .appliances import ApplianceHandling
from .base import Canceled, StepFailed, num_param

BAKED_COLOUR = (0.38, 0.22, 0.1, 1)


class OvenPrimitives(ApplianceHandling):
    """preheat, bake, cool, refrigerate, wait."""

    def _p_preheat(self, name, target, destination, params):
        t_c = num_param(params, 'temperature_c', float('nan'))
        if not math.isfinite(t_c):
            raise StepFailed('preheat needs temperature_c')
        if not self.s.min_temperature_c <= t_c <= self.s.max_temperature_c:
            raise StepFailed(f'temperature {t_c:.0f} degC outside [{self.s.min_temperature_c:.0f}, '
                             f'{self.s.max_temperature_c:.0f}]')
        oven = self.w.oven
        if oven.steady_state_c(False) < t_c:
            raise StepFailed(f'the oven cannot reach {t_c:.0f} degC (max {oven.steady_state_c(False):.0f})')
        self._plan_steps(2)
        if self.w.door_angle('oven') > self.w.cfg['oven']['door_closed_max_rad']:
            # a failed bake or a restore can leave the door open: no oven heats so
            self.close_door('r', 'oven')
        self._step('set_thermostat', f'{t_c:.0f} degC')
        oven.setpoint_c = t_c
        self.w.bake_target_c = t_c
        self._step('wait_preheat', '')
        t0 = self.w.sim_time
        tol = float(self.w.cfg['oven']['preheat_tolerance_c'])
        while oven.temperature_c < t_c - tol:
            if self.w.sim_time - t0 > self.s.max_preheat_s:
                return False, f'oven still at {oven.temperature_c:.0f} degC after {self.s.max_preheat_s:.0f} s', {}
            if self.canceled():
                raise Canceled()
            self.w.advance_clock(5.0)
        return True, f'oven at {oven.temperature_c:.1f} degC (set {t_c:.0f}) after {self.w.sim_time - t0:.0f} s', \
            {'preheat_s': self.w.sim_time - t0}

    def _p_bake(self, name, target, destination, params):
        target = target or 'cookie_sheet'
        self._obj(target, ('cookie_sheet',))
        if destination and destination != 'oven':
            raise StepFailed(f"bake destination must be the oven, not '{destination}'")
        duration = num_param(params, 'duration', num_param(params, 'duration_s', float('nan')))
        if not math.isfinite(duration) or duration <= 0:
            raise StepFailed('bake needs a positive duration (s)')
        if duration > 4 * 3600:
            raise StepFailed(f'bake duration {duration:.0f} s is longer than 4 h')
        t_c = num_param(params, 'temperature_c', self.w.oven.setpoint_c or float('nan'))
        if not math.isfinite(t_c):
            raise StepFailed('the oven is not preheated and no temperature_c was given')
        self._plan_steps(16)
        if abs(self.w.oven.setpoint_c - t_c) > 1 or self.w.oven.temperature_c < t_c - 5:
            ok, detail, _ = self._p_preheat('preheat', 'oven', '', {'temperature_c': t_c})
            if not ok:
                return False, detail, {}
        n_sheet = sum(self.w.contents(target).values())
        sheet = self.w.objects[target]
        for pt in self.w.particles:   # what is on the sheet is dough now (mixed or not)
            if pt.container == target and pt.state == 'raw':
                pt.state = 'mixed'
        self.w.bake_log.pop(target, None)
        failed = self._sheet_into(target, 'oven')
        if failed:
            return False, failed, {}
        # bake: time passes (the oven model regulates; nothing moves)
        self._step('bake', f'{duration:.0f} s at {t_c:.0f} degC')
        self.w.sleep()
        # the recipe time counts while the oven is closed and hot (it cooled a little with the door open)
        t_limit = self.w.sim_time + 2 * duration + 600
        while self.w.bake_log.get(target, 0.0) < duration - 1e-6 and self.w.sim_time < t_limit:
            if self.canceled():
                raise Canceled()
            self.w.advance_clock(min(10.0, max(1.0, duration - self.w.bake_log.get(target, 0.0))))
        baked = self.w.bake_log.get(target, 0.0)
        for pt in self.w.particles:
            if pt.container == target or pt.state == 'mixed':
                pt.state = 'baked'
                self.w.set_particle_colour(pt, BAKED_COLOUR)
        n_after = self._sheet_out_of(target, 'oven')
        sheet.state = 'baked'
        detail = f'baked {baked:.0f} s of {duration:.0f} s at {t_c:.0f} degC; sheet back on the {sheet.holder} with ' \
                 f'{n_after}/{n_sheet} particles; door {math.degrees(self.w.door_angle()):.0f} deg'
        data = {'baked_s': baked, 'kept': n_after / max(1, n_sheet)}
        if baked < 0.95 * duration:
            return False, f'underbaked: {detail}', data
        if sheet.holder != 'table':
            return False, f'sheet not back on the table: {detail}', data
        return True, detail, data

    # ================================================================== waiting
    def _duration(self, name: str, params: dict) -> float:
        d = num_param(params, 'duration', num_param(params, 'duration_s', 60.0 if name != 'wait' else float('nan')))
        if not math.isfinite(d) or d < 0:
            raise StepFailed(f'{name} needs a non-negative duration (s)')
        if d > self.s.wait_max_s:
            raise StepFailed(f'{name} duration {d:.0f} s is longer than {self.s.wait_max_s:.0f} s')
        return d

    def _let_time_pass(self, name: str, d: float) -> None:
        self._step(name, f'{d:.0f} s')
        self.w.sleep()
        t_end = self.w.sim_time + d
        while self.w.sim_time < t_end - 1e-6:
            if self.canceled():
                raise Canceled()
            self.w.advance_clock(min(30.0, t_end - self.w.sim_time))

    def _p_wait(self, name, target, destination, params):
        d = self._duration(name, params)
        self._plan_steps(1)
        self._let_time_pass(name, d)
        return True, f'{name}: {d:.0f} s passed', {}

    def _time_in_place(self, name: str, d: float, obj: str, state: str, note: str):
        """Cool or chill ``obj`` (if any) where it stands: only time passes, then its state is ``state``."""
        self._plan_steps(1)
        self._let_time_pass(name, d)
        if obj:
            self.w.objects[obj].state = state
        where = f' ({obj} {note})' if obj else ''
        return True, f'{name}: {d:.0f} s passed{where}', {'placed_on': self.w.support_of(obj) if obj else ''}

    def _p_cool(self, name, target, destination, params):
        """The sheet goes onto the cooling rack for the time, then back to its place; anything else
        (a bowl of dough) cools where it stands."""
        d = self._duration(name, params)
        obj = target if target in self.w.objects else ''
        if obj != 'cookie_sheet' or 'cooling_rack' not in self.w.objects:
            return self._time_in_place(name, d, obj, 'cooled', 'cooled where it stands')
        self._plan_steps(8)
        n0 = sum(self.w.contents(obj).values())
        rack = self.w.objects['cooling_rack'].geometry
        self._home_base()
        self._step('fetch_sheet', '')
        self._fetch_sheet(obj)
        self._step('carry_to_rack', '')
        self._set_sheet_down(obj, rack['home_xy'], rack['top_z'], 'table')
        on = self.w.support_of(obj)
        if on != 'cooling_rack':
            return False, f'the sheet did not land on the cooling rack (it is on {on})', {'placed_on': on}
        self._let_time_pass(name, d)
        self.w.objects[obj].state = 'cooled'
        self._step('sheet_back', 'to its place on the table')
        self._fetch_sheet(obj, put_at=rack['home_xy'])
        self._set_sheet_down(obj, self.w.objects[obj].geometry['home_xy'], self.w.cfg['table']['height_m'],
                             'table')
        self._home_base()
        n1 = sum(self.w.contents(obj).values())
        detail = f'{name}: {d:.0f} s on the cooling rack, then back on the {self.w.objects[obj].holder}; ' \
                 f'{n1}/{n0} particles kept'
        return True, detail, {'placed_on': on, 'kept': n1 / max(1, n0)}

    def _p_refrigerate(self, name, target, destination, params):
        """The sheet goes into the fridge (door opened, loaded, shut) for the time, then back to the
        table; a bowl chills where it stands (the fridge takes sheets)."""
        d = self._duration(name, params)
        obj = target if target in self.w.objects else ''
        if obj != 'cookie_sheet' or 'fridge' not in self.w.objects:
            return self._time_in_place(name, d, obj, 'chilled', 'chilled where it stands: the fridge takes sheets')
        self._plan_steps(14)
        n0 = sum(self.w.contents(obj).values())
        failed = self._sheet_into(obj, 'fridge')
        if failed:
            return False, failed, {'placed_on': self.w.support_of(obj)}
        self._let_time_pass(name, d)
        self.w.objects[obj].state = 'chilled'
        n1 = self._sheet_out_of(obj, 'fridge')
        detail = f'{name}: {d:.0f} s in the fridge ({self.w.cfg["fridge"]["inside_c"]:.0f} degC), ' \
                 f'door {math.degrees(self.w.door_angle("fridge")):.0f} deg; sheet back on the ' \
                 f'{self.w.objects[obj].holder}, {n1}/{n0} particles kept'
        if self.w.objects[obj].holder != 'table':
            return False, f'sheet not back on the table: {detail}', {'placed_on': 'fridge'}
        return True, detail, {'placed_on': 'fridge', 'kept': n1 / max(1, n0)}
