"""Core of the bridge's primitives: one ``run()`` entry point, dispatch by name, the result and settings
types, and the helpers every family shares (steps and feedback, checks, driving the base, homing).

The families (``pour``, ``mix``, ``scrape``, ``oven``, ``cut``, ``place``) are mixins over
:class:`PrimitivesBase`; ``run()`` finds a primitive's body as the method ``_p_<name>``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .. import perception as P
from ..motion import Motion, MotionResult
from ..world import DOOR_APPLIANCES, World, normalize_name

CLOCK = ('12', '3', '6', '9')
# direction from the bowl centre to the rim point of each clock position (robot faces +x)
CLOCK_DIR = {'12': (1.0, 0.0), '3': (0.0, -1.0), '6': (-1.0, 0.0), '9': (0.0, 1.0)}
CUT_PRIMITIVES = ('cut', 'slice', 'dice', 'halve', 'quarter', 'julienne', 'chop', 'mince')
# names the plan may use for the fixed objects (BakeBot: pour(butter, bowl), bake(pan, 20))
ALIASES = {'bowl': 'mixing_bowl', 'mixing': 'mixing_bowl', 'pan': 'cookie_sheet', 'tray': 'cookie_sheet',
           'oven_tray': 'cookie_sheet', 'baking_sheet': 'cookie_sheet', 'baking_tray': 'cookie_sheet',
           'sheet': 'cookie_sheet', 'pie_pan': 'cookie_sheet', 'board': 'cutting_board'}
SUPPORTED = ('mise_en_place', 'pour', 'mix', 'scrape', 'preheat', 'bake', 'grease', 'place', 'sprinkle',
             'drain', 'cool', 'refrigerate', 'wait') + CUT_PRIMITIVES


# how a primitive ended: the outcome constants of RunPrimitive.Result (same strings)
SUCCEEDED, FAILED, UNSUPPORTED, CANCELED, UNAVAILABLE = 'succeeded', 'failed', 'unsupported', 'canceled', 'unavailable'


@dataclass
class PrimitiveResult:
    """Outcome of one primitive (mirrors RunPrimitive.Result)."""

    outcome: str                  # SUCCEEDED | FAILED | UNSUPPORTED | CANCELED | UNAVAILABLE
    failure_reason: str = ''
    detail: str = ''
    sim_duration_s: float = 0.0
    motion_steps_done: int = 0
    data: dict = field(default_factory=dict)

    @property
    def success(self) -> bool:
        """True when the primitive succeeded."""
        return self.outcome == SUCCEEDED


@dataclass
class Settings:
    """Tolerances and defaults of the primitives (node parameters / config/pr2_sim_bridge.yaml)."""

    min_pour_transfer: float = 0.9           # fraction of a bowl's particles that must arrive
    min_mix_containment: float = 0.97        # fraction that must stay in the bowl while mixing
    min_scrape_transfer: float = 0.85
    default_pouring_angle_rad: float = 0.7854
    default_pouring_duration_s: float = 3.0   # the executive's default_pouring_duration_s too
    default_radius_fraction: float = 0.7     # the blade's centre: this fraction of the bowl's radius
    mix_wall_clearance_m: float = 0.004      # the blade's outer edge stays this far off the bowl's wall
    default_repetitions: int = 10             # mixing circles; the executive's default_mix_repetitions too
    grasp_tolerance_m: float = 0.012         # tool point vs. the real rim when the fingers close
    perception_gate_m: float = 0.08
    bowl_error_target_m: float = 0.01
    handle_error_target_m: float = 0.02
    lift_height_m: float = 0.12
    carry_clearance_m: float = 0.07          # bowl bottom above the destination rim while pouring
    pour_aim_offset_m: float = 0.035         # bowl axis offset against the pouring direction
    max_preheat_s: float = 3600.0
    min_temperature_c: float = 50.0
    max_temperature_c: float = 290.0
    scrape_tilt_deg: float = 165.0           # the mixing bowl is turned over the sheet this far
    scrape_shakes: int = 6
    door_open_push_rad: float = 0.9          # pulled this far by the arm, gravity does the rest
    wait_max_s: float = 86400.0


class Canceled(Exception):
    """Raised inside a primitive when the goal is canceled."""


class StepFailed(Exception):
    """A motion step failed; the message is the failure reason."""


def num_param(params: dict, name: str, default: float) -> float:
    """A numeric parameter, or StepFailed naming it when it is not a number."""
    v = params.get(name, default)
    try:
        return float(v)
    except (TypeError, ValueError) as exc:
        raise StepFailed(f'parameter {name}={v!r} is not a number') from exc


class PrimitivesBase:
    """The baking primitives over one world: state, ``run()`` and the shared helpers."""

    def __init__(self, world: World, motion: Motion | None = None, camera: P.HeadCamera | None = None,
                 settings: Settings | None = None):
        self.w = world
        self.m = motion or Motion(world)
        self.cam = camera or P.HeadCamera(world)
        self.s = settings or Settings()
        self.feedback: Callable[[int, int, str, str], None] | None = None
        self.canceled: Callable[[], bool] = lambda: False
        #: set when the process stops: a canceled primitive then leaves the arms where they are (no homing
        #: motion that would still step the physics while the node is being torn down)
        self.stopping = False
        self.perception_errors: dict[str, float] = {}
        self.metrics: dict[str, list] = {'pour_transfer': [], 'mix_containment': [], 'scrape_transfer': []}
        self._step_i = 0
        self._step_n = 0
        self.initial_counts: dict[str, int] = {}

    # ================================================================== entry point
    def run(self, primitive: str, target: str = '', destination: str = '', params: dict | None = None,
            feedback: Callable | None = None, canceled: Callable[[], bool] | None = None) -> PrimitiveResult:
        """Run one primitive; never raises for bad input (the result says what went wrong)."""
        name = (primitive or '').strip().lower()
        params = dict(params or {})
        self.feedback = feedback
        self.canceled = canceled or (lambda: False)
        self.m.canceled = self.canceled
        self._step_i = 0
        self._step_n = 0
        t0 = self.w.sim_time
        ok, reason, detail, data, outcome = False, '', '', {}, FAILED
        if name not in SUPPORTED:
            return PrimitiveResult(UNSUPPORTED, f"unsupported primitive '{primitive}'")
        fn = getattr(self, '_p_' + ('cut' if name in CUT_PRIMITIVES else name))
        try:
            tgt = normalize_name(target or '')
            dst = normalize_name(destination or '')
            tgt = ALIASES.get(tgt, tgt) if tgt not in self.w.objects else tgt
            dst = ALIASES.get(dst, dst) if dst not in self.w.objects else dst
            ok, detail, data = fn(name, tgt, dst, params)
            reason = '' if ok else detail
        except Canceled:
            ok, reason, detail, data, outcome = False, 'canceled', 'canceled by the client', {}, CANCELED
        except StepFailed as exc:
            ok, reason, detail, data = False, str(exc), str(exc), {}
        except Exception as exc:  # noqa: BLE001 - bad input or a sim error must not kill the bridge
            ok, reason, detail, data = False, f'{type(exc).__name__}: {exc}', '', {}
        finally:
            self.m.canceled = lambda: False
            if not ok and not self.stopping:
                self._release_all()
            self._tidy()
        return PrimitiveResult(SUCCEEDED if ok else outcome, reason, detail, self.w.sim_time - t0, self._step_i, data)

    def _release_all(self) -> None:
        """After a failure: let go of whatever is held (it drops where it is) and tuck the arms."""
        held = False
        for arm in ('r', 'l'):
            if self.w.held(arm):
                held = True
                self.m.set_gripper(arm, self.w.cfg['robot']['gripper_open'])
                self.w.detach(arm)
        if held:
            self.w.step(int(0.5 / self.w.dt))
        for arm in ('r', 'l'):
            try:
                self._home_arm(arm)
            except (StepFailed, Canceled):
                pass

    def _tidy(self) -> None:
        """After a primitive: resting grains where their containers are, then dormant (cheap stepping)."""
        self.w.follow_resting_grains()
        self.w.sleep()

    # ================================================================== helpers
    def _plan_steps(self, n: int) -> None:
        self._step_n = max(self._step_n, n)

    def _step(self, motion: str, detail: str = '') -> None:
        if self.canceled():
            raise Canceled()
        self._step_i += 1
        if self.feedback:
            self.feedback(self._step_i, max(self._step_n, self._step_i), motion, detail)

    def _ok(self, r: MotionResult, what: str) -> None:
        if r.reason == 'canceled':
            raise Canceled()
        if not r.ok:
            raise StepFailed(f'{what}: {r.reason}')

    def _obj(self, name: str, kinds: tuple | None = None):
        obj = self.w.objects.get(name)
        if obj is None and name in dict(self.w.pantry) and (kinds is None or 'ingredient_bowl' in kinds):
            obj = self._restock(name)
        if obj is None:
            raise StepFailed(f"no object '{name}' in the kitchen")
        if kinds and obj.kind not in kinds:
            raise StepFailed(f"'{name}' is a {obj.kind}, expected {' or '.join(kinds)}")
        return obj

    def _restock(self, name: str):
        """Set a waiting bowl of the mise en place out on a free slot: one no bowl stands on, or one whose
        bowl was poured out and put back (the emptied bowl is taken away). BakeBot's mise en place is a
        person's job; with more bowls than the table holds, the person sets the next one out when there is room.
        With every slot holding a full bowl (bowls only a person's steps use, or that later steps need), the
        person swaps: the bowl set out longest ago goes back to wait, full, and comes out again when asked for."""
        g = self.w.cfg['ingredient_grid']
        bowls = [o for o in self.w.objects.values() if o.kind == 'ingredient_bowl']
        n_slots = int(g['rows']) * int(g['cols'])
        full = [o for o in bowls if o.holder == 'table' and sum(self.w.contents(o.name).values())]
        if len({int(o.geometry.get('slot', -1)) for o in full}) >= n_slots:
            oldest = min(full, key=lambda o: o.geometry.get('set_out', 0.0))
            self.w.return_to_pantry(oldest.name)
            bowls.remove(oldest)
        for slot in range(n_slots):
            here = [o for o in bowls if int(o.geometry.get('slot', -1)) == slot and o.holder == 'table']
            if any(sum(self.w.contents(o.name).values()) for o in here):
                continue
            for o in here:
                self.w.remove_object(o.name)
            consistency = dict(self.w.pantry)[name]
            self.w.pantry = [(i, c) for i, c in self.w.pantry if i != name]
            colour = list(self.initial_counts).index(name) if name in self.initial_counts else len(self.initial_counts)
            obj = self.w.add_ingredient_bowl(name, slot, consistency=consistency, colour_index=colour)
            obj.geometry['set_out'] = self.w.sim_time
            self.w.wake(name)
            self.w.step(int(0.4 / self.w.dt))
            self.w.sleep()
            self.initial_counts[name] = sum(self.w.contents(name).values())
            return obj
        raise StepFailed(f"no free table slot for the '{name}' bowl: every slot holds a bowl not yet poured")

    def _table_x(self) -> float:
        return float(self.w.cfg['robot']['table_base_xy'][0])

    def _drive(self, x: float, y: float, location: str) -> None:
        carrying = self.w.held('r') or self.w.held('l')
        rc = self.w.cfg['robot']
        speed = float(rc['base_speed_m_s']) * (0.5 if carrying else 1.0)
        x0, y0 = self.w.base_xy
        aisle = float(rc.get('aisle_x_m', min(x0, x)))
        passed = [a for a in DOOR_APPLIANCES if a in self.w.cfg and a != location
                  and min(y0, y) < float(self.w.cfg[a]['center_y_m']) < max(y0, y)]
        if carrying and passed and min(x0, x) > aisle:
            # past another appliance with something in hand: along the aisle, or what is held (the sheet on
            # the way to the fridge) pushes the closed door in past its frame, and the oven is not found again
            self._ok(self.m.drive_base(aisle, y0, 0.0, speed=speed), 'base motion (back into the aisle)')
            self._ok(self.m.drive_base(aisle, y, 0.0, speed=speed), f"base motion (along the aisle past the {', '.join(passed)})")
        self._ok(self.m.drive_base(x, y, 0.0, speed=speed), 'base motion')
        self.w.base_location = location
        torso = rc.get(f'{location}_torso_lift_m', rc['torso_lift_m']) if location in DOOR_APPLIANCES \
            else rc['torso_lift_m']
        if abs(self.m.torso() - torso) > 0.005:
            self.m.set_torso(torso)
            self.w.step(int(0.2 / self.w.dt))

    def _drive_for_arm(self, arm: str, y: float, x: float | None = None, shift_x: float = 0.0) -> None:
        """Stand at the table so ``arm``'s shoulder is in line with world y (and closer for far objects);
        ``shift_x``: stand that much further forward (negative: back) than the usual place."""
        by = y + (0.19 if arm == 'r' else -0.19)
        bx = self._table_x()
        edge = self.w.cfg['table']['center_xy'][0] - self.w.cfg['table']['size_m'][0] / 2
        if x is not None:   # step in towards the table edge for the back row (the base front stays clear)
            bx = float(np.clip(x - 0.66, bx, edge - 0.35))
        bx = float(np.clip(bx + shift_x, self._table_x() - 0.15, edge - 0.35))
        tol_x = 0.01 if shift_x else 0.03
        if abs(by - self.w.base_xy[1]) > 0.03 or abs(bx - self.w.base_xy[0]) > tol_x \
                or self.w.base_location != 'table':
            self._drive(bx, by, 'table')

    def _carry_base(self, arm: str, target_y: float) -> None:
        """Shift the base sideways so ``arm``'s tool can reach world ``target_y`` without reaching across."""
        tp, _ = self.w.tool_pose(arm)
        dy = target_y - tp[1]
        if abs(dy) > 0.03:
            self._drive(self.w.base_xy[0], self.w.base_xy[1] + dy, 'table')

    def _home_base(self) -> None:
        tx, ty = self.w.cfg['robot']['table_base_xy']
        if self.w.base_location != 'table' or math.hypot(self.w.base_xy[0] - tx, self.w.base_xy[1] - ty) > 0.03:
            self._drive(tx, ty, 'table')

    def _home_arm(self, arm: str) -> None:
        r = self.m.go_home(arm)
        if not r.ok:   # the planner may refuse from a tight spot: straight joint move
            r = self.m.move_joints(arm, np.array(self.w.cfg['robot'][f'{arm}_arm_home'], float), plan=False)
        self._ok(r, f'{arm} arm home')
