"""Baking motion primitives of the simulated PR2 (BakeBot 4.4), checked in the world.

``Primitives(world, motion, camera).run(name, target, destination, params, feedback, canceled)`` runs one
primitive and returns a :class:`PrimitiveResult`. Every primitive is a sequence of motion steps (feedback
once per step). Primitives act on PERCEIVED poses (head camera -> tabletop segmentation -> layout
matching, oven handle in the point cloud); the simulator's ground truth is used only to CHECK the outcome
(particles now in the bowl, door angle, sheet inside the oven, pieces on the board) and to score the
perception. Parameters follow PARAMS.md (AKG names: pouring_angle_max (rad), pouring_duration (s),
radius_fraction_max, repetitions, motion, temperature_c, duration (s), position, tool, ...).

Pouring angle: the AKG angle (1-45 degrees for liquids) is read as the lip angle below the horizontal,
so the bowl is rolled to 90 deg + angle from upright (e.g. 45 deg -> 135 deg tilt).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from . import perception as P
from .motion import Motion, MotionResult, quat_from_axes, quat_matrix
from .world import DOOR_APPLIANCES, World, normalize_name

CLOCK = ('12', '3', '6', '9')
# direction from the bowl centre to the rim point of each clock position (robot faces +x)
CLOCK_DIR = {'12': (1.0, 0.0), '3': (0.0, -1.0), '6': (-1.0, 0.0), '9': (0.0, 1.0)}
CUT_PRIMITIVES = ('cut', 'slice', 'dice', 'halve', 'quarter', 'julienne', 'chop', 'mince')
BAKED_COLOUR = (0.38, 0.22, 0.1, 1)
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
    default_radius_fraction: float = 0.7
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


def _num(params: dict, name: str, default: float) -> float:
    v = params.get(name, default)
    try:
        return float(v)
    except (TypeError, ValueError) as exc:
        raise StepFailed(f'parameter {name}={v!r} is not a number') from exc


class Primitives:
    """The baking primitives over one world."""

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
        """After a primitive: dormant particles (cheap stepping)."""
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
        if obj is None:
            raise StepFailed(f"no object '{name}' in the kitchen")
        if kinds and obj.kind not in kinds:
            raise StepFailed(f"'{name}' is a {obj.kind}, expected {' or '.join(kinds)}")
        return obj

    def _table_x(self) -> float:
        return float(self.w.cfg['robot']['table_base_xy'][0])

    def _drive(self, x: float, y: float, location: str) -> None:
        carrying = self.w.held('r') or self.w.held('l')
        speed = float(self.w.cfg['robot']['base_speed_m_s']) * (0.5 if carrying else 1.0)
        self._ok(self.m.drive_base(x, y, 0.0, speed=speed), 'base motion')
        self.w.base_location = location
        rc = self.w.cfg['robot']
        torso = rc.get(f'{location}_torso_lift_m', rc['torso_lift_m']) if location in DOOR_APPLIANCES \
            else rc['torso_lift_m']
        if abs(self.m.torso() - torso) > 0.005:
            self.m.set_torso(torso)
            self.w.step(int(0.2 / self.w.dt))

    def _drive_for_arm(self, arm: str, y: float, x: float | None = None) -> None:
        """Stand at the table so ``arm``'s shoulder is in line with world y (and closer for far objects)."""
        by = y + (0.19 if arm == 'r' else -0.19)
        bx = self._table_x()
        if x is not None:   # step in towards the table edge for the back row (the base front stays clear)
            edge = self.w.cfg['table']['center_xy'][0] - self.w.cfg['table']['size_m'][0] / 2
            bx = float(np.clip(x - 0.66, bx, edge - 0.35))
        if abs(by - self.w.base_xy[1]) > 0.03 or abs(bx - self.w.base_xy[0]) > 0.03 \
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
        lo = [tc['center_xy'][0] - tc['size_m'][0] / 2, tc['center_xy'][1] - tc['size_m'][1] / 2, top - 0.05]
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
                raise StepFailed(f"perception: '{n}' not found near its expected place")
            pos = np.array([xy[0], xy[1], seg.table_z])
            obj.perceived_pose = (pos.tolist(), [0.0, 0.0, 0.0, 1.0])
            gt, _ = w.pose(n)
            errors[n] = float(np.linalg.norm(gt[:2] - xy))
            self.perception_errors[n] = errors[n]
        return errors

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

    # ================================================================== mise en place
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
        if len(bowls) > slots:
            raise StepFailed(f'{len(bowls)} ingredient bowls do not fit the {slots} table slots')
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
        for slot, ing in enumerate(bowls):
            self.w.add_ingredient_bowl(ing, slot, consistency=str(params.get(f'consistency_{ing}', 'powder')))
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
        data = {'perception_error_m': errors, 'particles': self.initial_counts}
        if bad:
            detail += f' (above {self.s.bowl_error_target_m * 100:.0f} cm: {sorted(bad)})'
        return True, detail, data

    # ================================================================== pour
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
        angle = _num(params, 'pouring_angle_max', self.s.default_pouring_angle_rad)
        if not 0.0 < angle <= math.pi / 2:
            raise StepFailed(f'pouring_angle_max {angle} rad outside (0, pi/2]')
        duration = _num(params, 'pouring_duration', self.s.default_pouring_duration_s)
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
        detail = f'{moved}/{n0} particles of {target} into {destination} ({frac * 100:.1f}%), ' \
                 f'grasp at {clock} o\'clock, {arm} arm, bowl now in {self.w.objects[target].holder}'
        data = {'transfer': frac, 'grasp': clock, 'arm': arm}
        if frac < self.s.min_pour_transfer:
            return False, f'only {frac * 100:.0f}% of {target} reached {destination}: {detail}', data
        return True, detail, data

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

    # ================================================================== mix
    def _p_mix(self, name, target, destination, params):
        target = target or 'mixing_bowl'
        bowl = self._obj(target, ('mixing_bowl', 'ingredient_bowl'))
        n0 = sum(self.w.contents(target).values())
        if n0 == 0:
            raise StepFailed(f"nothing to mix in '{target}'")
        frac = _num(params, 'radius_fraction_max', self.s.default_radius_fraction)
        if not 0.05 <= frac <= 0.95:
            raise StepFailed(f'radius_fraction_max {frac} outside [0.05, 0.95]')
        reps = int(_num(params, 'repetitions', self.s.default_repetitions))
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
        rho = frac * g['inner_radius'] - sp['blade'][0] / 2
        rho = max(0.01, rho)
        self._step(f'mix_{motion}', f'{reps} x radius {rho:.3f} m ({frac:.2f} of the bowl radius)')
        way = []
        n = 16
        for k in range(1, reps * n + 1):
            a = 2 * math.pi * k / n
            if motion in ('orbital', 'folding'):
                # an orbit: a small circle whose centre travels round the bowl
                r_small = 0.3 * rho
                big = rho - r_small
                off = np.array([big * math.cos(a / 3) + r_small * math.cos(a),
                                big * math.sin(a / 3) + r_small * math.sin(a), 0])
            else:
                off = np.array([rho * math.cos(a), rho * math.sin(a), 0])
            way.append((depth + off, quat))
        # move out to the circle first
        self._ok(self.m.move_cartesian('r', way[-1][0], quat, step_m=0.01), 'spatula to the circle')
        tips = []
        def record(_w=None):
            sp_pos, _ = self.w.pose('spatula')
            tips.append(sp_pos - np.array([0, 0, sp['length']]))
        self.m.step_cb = record
        mc = self.w.cfg.get('mixing', {})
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
        self._ok(self.m.move_cartesian('r', above, quat), 'lift spatula')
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
        self.metrics['mix_containment'].append(contain)
        sel, pts = self.w.particle_positions()
        for pt, in_bowl in zip(sel, self.w.inside_bowl(target, pts)):
            if in_bowl:
                pt.state = 'mixed'   # sticky batter from now on (set when it is woken); keeps its colour
                if pt.active:
                    self.w.set_batter_dynamics(pt)
        mixed = index_after.passed(threshold)
        if mixed:
            bowl.state = 'mixed'

        def fmt(ix):
            return '-' if ix.value is None else f'{ix.value:.2f}'
        detail = f'{motion} x{reps}' + (f' + {extra} rounds' if extra else '') + \
                 f' at {frac:.2f} of the radius; mixing index {fmt(index_before)} -> ' \
                 f'{fmt(index_after)} (mixed at {threshold:.2f}); {n1}/{n0} particles stayed in {target} ' \
                 f'({contain * 100:.1f}%), {moved * 100:.0f}% of the grains moved, spatula tip inside the bowl ' \
                 f'{inside * 100:.0f}% of the time'
        data = {'containment': contain, 'moved_fraction': moved, 'tip_inside': inside,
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

    # ================================================================== scrape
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

    # ================================================================== oven
    def _p_preheat(self, name, target, destination, params):
        t_c = _num(params, 'temperature_c', float('nan'))
        if not math.isfinite(t_c):
            raise StepFailed('preheat needs temperature_c')
        if not self.s.min_temperature_c <= t_c <= self.s.max_temperature_c:
            raise StepFailed(f'temperature {t_c:.0f} degC outside [{self.s.min_temperature_c:.0f}, '
                             f'{self.s.max_temperature_c:.0f}]')
        oven = self.w.oven
        if oven.steady_state_c(False) < t_c:
            raise StepFailed(f'the oven cannot reach {t_c:.0f} degC (max {oven.steady_state_c(False):.0f})')
        self._plan_steps(2)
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

    def _p_bake(self, name, target, destination, params):
        target = target or 'cookie_sheet'
        self._obj(target, ('cookie_sheet',))
        if destination and destination != 'oven':
            raise StepFailed(f"bake destination must be the oven, not '{destination}'")
        duration = _num(params, 'duration', _num(params, 'duration_s', float('nan')))
        if not math.isfinite(duration) or duration <= 0:
            raise StepFailed('bake needs a positive duration (s)')
        if duration > 4 * 3600:
            raise StepFailed(f'bake duration {duration:.0f} s is longer than 4 h')
        t_c = _num(params, 'temperature_c', self.w.oven.setpoint_c or float('nan'))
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

    def _fetch_sheet(self, target: str, put_at=None) -> None:
        """Pick the sheet up by its lip (left arm) and lift it: from the table where perception
        finds it, or from where the robot put it (``put_at``, e.g. the cooling rack)."""
        sheet = self.w.objects[target]
        if put_at is None:
            sy = (sheet.perceived_pose[0][1] if sheet.perceived_pose else sheet.geometry['home_xy'][1])
            self._drive_for_arm('l', sy)
            self.perceive([target])
            sc = self._perceived(target)
        else:
            self._drive(self._table_x(), put_at[1] - 0.19, 'table')
            sc, _ = self.w.pose(target)
        self.w.wake(target)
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
        self.w.wake(target)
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
        self.w.objects[target].perceived_pose = None   # looked for afresh next time

    # ================================================================== waiting
    def _duration(self, name: str, params: dict) -> float:
        d = _num(params, 'duration', _num(params, 'duration_s', 60.0 if name != 'wait' else float('nan')))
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

    def _p_cool(self, name, target, destination, params):
        """The sheet goes onto the cooling rack for the time, then back to its place; anything else
        (a bowl of dough) cools where it stands."""
        d = self._duration(name, params)
        obj = target if target in self.w.objects else ''
        if obj != 'cookie_sheet' or 'cooling_rack' not in self.w.objects:
            self._plan_steps(1)
            self._let_time_pass(name, d)
            if obj:
                self.w.objects[obj].state = 'cooled'
            where = f' ({obj} cooled where it stands)' if obj else ''
            return True, f'{name}: {d:.0f} s passed{where}', {'placed_on': self.w.support_of(obj) if obj else ''}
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
            self._plan_steps(1)
            self._let_time_pass(name, d)
            if obj:
                self.w.objects[obj].state = 'chilled'
            where = f' ({obj} chilled where it stands: the fridge takes sheets)' if obj else ''
            return True, f'{name}: {d:.0f} s passed{where}', {'placed_on': self.w.support_of(obj) if obj else ''}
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

    # ================================================================== cutting
    def _p_cut(self, name, target, destination, params):
        obj = self._obj(target, ('solid_ingredient',))
        default_cuts = {'halve': 1, 'quarter': 3, 'slice': 4, 'cut': 2, 'dice': 4, 'julienne': 5,
                        'chop': 4, 'mince': 6}[name]
        reps = int(_num(params, 'repetitions', default_cuts))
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

    # ================================================================== the rest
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
