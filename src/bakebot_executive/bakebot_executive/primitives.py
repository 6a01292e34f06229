"""Baking primitives: STRIPS-style preconditions, effects and goals over motion primitives (BakeBot 4.3/4.4).

A *baking primitive* is one cooking action of the plan (pour, mix, bake, ...). Its plan-level rules
(preconditions and effects over the kitchen) are ``kitchen.py``'s, the one kitchen model that plan
inference uses too (see ``machine.precondition`` / ``machine.effects``). Here it gets a generator
of *motion operators*: bridge goals (``RunPrimitive`` primitives) each with STRIPS preconditions and
effects over facts read from ``/pr2/world_state``, plus a goal in world terms.

Executing a baking primitive = read the world state, turn it into Boolean predicates
(:func:`world_facts`), search a motion-primitive sequence reaching the goal (:func:`plan_motions`),
run it; on failure read the state again and plan again with the next grasp orientation or another
approach (``attempt`` > 0). Pure Python, no rclpy.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field, replace
import math
import re
from typing import Any, Iterable, Mapping, Sequence

from .kitchen import COOKIE_SHEET, CUT_PRIOR, CUTTING_BOARD, MIXING_BOWL, OVEN
from .ports import CallStatus
from .settings import param

Fact = tuple[str, ...]

FIXED_OBJECTS = frozenset({MIXING_BOWL, COOKIE_SHEET, OVEN, CUTTING_BOARD, 'knife', 'spatula'})

#: The kitchen's cutting primitives, plus chop/mince (sent to the bridge as cut).
CUT_FAMILY = tuple(CUT_PRIOR) + ('chop', 'mince')
#: Baking primitives the robot has motion primitives for (the bridge primitive names of the team contract).
ROBOT_PRIMITIVES = (
    'pour', 'mix', 'scrape', 'preheat', 'bake', 'cut', 'slice', 'dice', 'halve', 'quarter', 'julienne',
    'grease', 'place', 'sprinkle', 'drain', 'cool', 'refrigerate', 'wait')
HUMAN = 'human'


def norm_name(text: str) -> str:
    """Normalise an ingredient or object name to a world object name ("Brown Sugar" -> "brown_sugar")."""
    name = re.sub(r'[^a-z0-9]+', '_', str(text).strip().lower()).strip('_')
    return name


@dataclass(frozen=True)
class Param:
    """One action/motion parameter (mirrors bakebot_interfaces/ActionParameter)."""

    name: str
    value: str
    numeric: float | None = None
    unit: str = ''
    source: str = ''

    @classmethod
    def number(cls, name: str, value: float, unit: str, source: str) -> 'Param':
        """Build a numeric parameter."""
        return cls(name, _fmt(value), float(value), unit, source)

    @classmethod
    def symbol(cls, name: str, value: str, source: str) -> 'Param':
        """Build a symbolic parameter."""
        return cls(name, str(value), None, '', source)

    def to_dict(self) -> dict:
        """Plain dict (JSON friendly)."""
        return {'name': self.name, 'value': self.value, 'numeric': self.numeric,
                'unit': self.unit, 'source': self.source}


def _fmt(value: float) -> str:
    v = float(value)
    return str(int(v)) if v.is_integer() else f'{v:.6g}'


def params_by_name(params: Iterable[Param]) -> dict[str, Param]:
    """Index parameters by name (first one wins)."""
    out: dict[str, Param] = {}
    for p in params:
        out.setdefault(p.name, p)
    return out


@dataclass(frozen=True)
class MotionPrimitive:
    """One goal for /pr2/run_primitive."""

    primitive: str
    target: str = ''
    destination: str = ''
    parameters: tuple[Param, ...] = ()

    def param(self, name: str) -> Param | None:
        """The parameter called name, or None."""
        return params_by_name(self.parameters).get(name)

    def describe(self) -> str:
        """Short human-readable form, e.g. pour(butter -> mixing_bowl)."""
        arrow = f' -> {self.destination}' if self.destination else ''
        return f'{self.primitive}({self.target}{arrow})'


@dataclass(frozen=True)
class Strips:
    """STRIPS-style preconditions, effects and goal over ground facts."""

    pre: frozenset = frozenset()
    add: frozenset = frozenset()
    delete: frozenset = frozenset()
    goal: frozenset = frozenset()

    def applicable(self, facts: frozenset) -> bool:
        """True when every precondition holds."""
        return self.pre <= facts

    def missing(self, facts: frozenset) -> frozenset:
        """Preconditions that do not hold."""
        return self.pre - facts

    def apply(self, facts: frozenset) -> frozenset:
        """State after the effects."""
        return (facts - self.delete) | self.add


@dataclass(frozen=True)
class MotionOp:
    """A motion primitive with STRIPS preconditions/effects over world facts."""

    motion: MotionPrimitive
    strips: Strips


@dataclass(frozen=True)
class BakingPrimitive:
    """One cooking action of the plan: its name, arguments and motion parameters."""

    name: str
    args: Mapping[str, Any]
    parameters: tuple[Param, ...] = ()

    def describe(self) -> str:
        """E.g. pour(ingredient=butter, destination=mixing_bowl)."""
        inner = ', '.join(f'{k}={v}' for k, v in self.args.items())
        return f'{self.name}({inner})'


@dataclass(frozen=True)
class ObjectView:
    """One object of the world state."""

    name: str
    kind: str = ''
    contents: tuple[str, ...] = ()
    particle_count: int = 0
    holder: str = ''
    state: str = ''            # the bridge's word for it: raw, mixed, filled, baked, greased ... ('' = not told)

    @property
    def nonempty(self) -> bool:
        """True when the object holds something."""
        return bool(self.contents) or self.particle_count > 0


@dataclass(frozen=True)
class WorldView:
    """Snapshot of /pr2/world_state, as plain data (``status`` says whether it could be read)."""

    status: CallStatus = CallStatus.OK
    error: str = ''
    sim_time_s: float = 0.0
    base_location: str = ''
    objects: Mapping[str, ObjectView] = field(default_factory=dict)
    oven_temperature_c: float = 0.0
    oven_setpoint_c: float = 0.0
    oven_door_angle_rad: float = 0.0
    oven_contents: tuple[str, ...] = ()

    @property
    def ok(self) -> bool:
        """True when the bridge answered with a world state."""
        return self.status is CallStatus.OK

    @property
    def reports_states(self) -> bool:
        """True when the world says what state its objects are in (baked, mixed, ...)."""
        return any(o.state for o in self.objects.values())


@dataclass(frozen=True)
class Defaults:
    """Parameter defaults used when neither the recipe nor the AKG give one (node parameters default_*)."""

    pouring_angle_max_rad: float = param(1.5, 'rad, pour tilt when the AKG gives none (bridge: (0, pi/2])',
                                         (0.01, 1.5707))
    pouring_duration_s: float = param(3.0, 's, pour duration when the AKG gives none', (0.0, 600.0))
    mix_motion: str = param('circular', 'mix motion when the AKG gives none')
    mix_radius_fraction_max: float = param(0.7, '1, mixing radius / bowl radius when the AKG gives none',
                                           (0.0, 1.0))
    mix_repetitions: int = param(10, 'mixing repetitions when the AKG gives none', (1, 1000))
    cut_repetitions: int = param(4, 'cuts when the AKG gives none', (1, 1000))
    cut_position: str = param('slicing_position', 'cut position when the AKG gives none')
    cut_tool: str = param('knife', 'cutting tool when the AKG gives none')
    bake_temperature_c: float = param(180.0, 'degC when neither recipe nor oven give one', (0.0, 300.0))
    bake_duration_s: float = param(900.0, 's when the recipe gives none', (0.0, 86400.0))
    cool_duration_s: float = param(60.0, 's for cool/refrigerate without a duration', (0.0, 86400.0))
    wait_duration_s: float = param(60.0, 's for wait without a duration', (0.0, 86400.0))
    grasp_orientations: tuple[str, ...] = param(('12', '3', '6', '9'),
                                                'bowl grasp orientations, tried in order on failure',
                                                name='grasp_orientations')
    retry_radius_scale: float = param(0.8, '1, mixing radius factor per retry (another approach)', (0.1, 1.0),
                                      name='retry_radius_scale')
    temperature_tolerance_c: float = 1.0


@dataclass(frozen=True)
class PlanContext:
    """What the motion planner knows besides the world state."""

    attempt: int = 0
    failed_orientations: tuple[str, ...] = ()
    unused_ingredients: tuple[str, ...] = ()
    consistencies: Mapping[str, str] = field(default_factory=dict)
    defaults: Defaults = field(default_factory=Defaults)
    #: retries that stir a tighter circle: every failed try but a mix that only did not mix (a tighter
    #: circle sweeps fewer grains: at 0.45 of the radius 6-18% of them moved, and the index fell)
    tighter: int = 0


@dataclass(frozen=True)
class MotionPlan:
    """Result of motion planning for one baking primitive."""

    motions: tuple[MotionPrimitive, ...] | None
    note: str = ''

    @property
    def found(self) -> bool:
        """True when a plan (possibly empty: goal already holds) exists."""
        return self.motions is not None


def _arg(args: Mapping[str, Any], name: str, default: Any = '') -> Any:
    value = args.get(name, default)
    return default if value in (None, '') else value


def _num(value: Any) -> float | None:
    try:
        f = float(value)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


def describe_facts(facts: Iterable[Fact]) -> str:
    """'unused(butter), nonempty(mixing_bowl)'."""
    return ', '.join(f'{f[0]}({", ".join(f[1:])})' for f in sorted(facts))


# --------------------------------------------------------------------------------------------
# World-level model: predicates from /pr2/world_state and motion operators over them.
# --------------------------------------------------------------------------------------------

def world_facts(world: WorldView, defaults: Defaults | None = None) -> frozenset:
    """Boolean planning predicates inferred from the world state (BakeBot 4.4 step 1)."""
    d = defaults or Defaults()
    facts: set[Fact] = set()
    for name, obj in world.objects.items():
        facts.add(('present', name))
        if obj.nonempty:
            facts.add(('nonempty', name))
        for c in obj.contents:
            facts.add(('contains', name, norm_name(c)))
        if obj.holder:
            facts.add(('at', name, norm_name(obj.holder)))
    for c in world.oven_contents:
        facts.add(('contains', OVEN, norm_name(c)))
        facts.add(('at', norm_name(c), OVEN))
    if world.oven_setpoint_c > 0:
        facts.add(('oven_at', _temp_key(world.oven_setpoint_c, d)))
    mb, sheet = world.objects.get(MIXING_BOWL), world.objects.get(COOKIE_SHEET)
    if mb is not None and sheet is not None and not mb.nonempty and sheet.nonempty:
        facts.add(('transferred', MIXING_BOWL, COOKIE_SHEET))
    return frozenset(facts)


def _temp_key(temp_c: float, d: Defaults) -> str:
    step = max(d.temperature_tolerance_c, 1e-3)
    return _fmt(round(float(temp_c) / step) * step)


def _with_defaults(params: Sequence[Param], wanted: Sequence[Param]) -> tuple[Param, ...]:
    """params plus each of wanted whose name is not already there."""
    have = {p.name for p in params}
    return tuple(params) + tuple(p for p in wanted if p.name not in have)


def _override(params: Sequence[Param], new: Param) -> tuple[Param, ...]:
    return tuple(p for p in params if p.name != new.name) + (new,)


#: The furthest the bridge tilts a bowl (PARAMS.md: pouring_angle_* in (0, pi/2]).
BRIDGE_MAX_TILT_RAD = math.pi / 2


def _within_bridge_tilt(params: Sequence[Param], sprinkle: bool = False) -> tuple[Param, ...]:
    """The AKG's pouring profiles tip powders and solids past horizontal (100-135 deg); the bridge's bowl
    stops at pi/2, where all of a powder runs out too. A pour's angles are clamped there (their source says
    so). A sprinkle's are dropped: tipped to pi/2 a bowl empties, and the bridge's own shallow sprinkling
    tilt is the nearer reading of a shaker held upside down."""
    out = tuple(params)
    for p in params:
        if p.name in ('pouring_angle_max', 'pouring_angle_min') and p.numeric is not None and \
                p.numeric > BRIDGE_MAX_TILT_RAD:
            out = tuple(q for q in out if q.name != p.name)
            if not sprinkle:
                out += (Param.number(p.name, BRIDGE_MAX_TILT_RAD, p.unit or 'rad',
                                     f'{p.source}, clamped from {p.value} to the bridge limit'),)
    return out


def _mise_op(ingredients: Sequence[str], consistencies: Mapping[str, str]) -> MotionOp:
    params: list[Param] = []
    for ing in ingredients:
        params.append(Param.symbol('ingredient', ing, 'recipe'))
        # the same again under a unique name, for readers that index parameters by name (a dict
        # keeps only the last 'ingredient'); pr2_sim_bridge reads 'ingredient' and 'ingredient_*'
        params.append(Param.symbol(f'ingredient_{ing}', ing, 'recipe'))
        if consistencies.get(ing):
            params.append(Param.symbol(f'consistency_{ing}', consistencies[ing], 'akg'))
    motion = MotionPrimitive('mise_en_place', '', '', tuple(params))
    add = frozenset(('present', i) for i in ingredients) | {('present', MIXING_BOWL), ('present', COOKIE_SHEET)}
    return MotionOp(motion, Strips(add=add, delete=frozenset({('nonempty', MIXING_BOWL)})))


def mise_en_place(ingredients: Iterable[str], consistencies: Mapping[str, str] | None = None) -> MotionPrimitive:
    """The mise_en_place bridge goal for the recipe's ingredients (in order, no duplicates)."""
    seen: list[str] = []
    for i in ingredients:
        n = norm_name(i)
        if n and n not in seen and n not in FIXED_OBJECTS:
            seen.append(n)
    return _mise_op(seen, consistencies or {}).motion


def _world_was_reset(ing: str, world: WorldView) -> bool:
    """True when ing's bowl is missing and nothing was prepared yet (e.g. the simulator restarted).

    Only then may the planner insert a mise_en_place: it resets the kitchen, so it must never run
    while the mixing bowl or the cookie sheet hold something.
    """
    if ing in world.objects:
        return False
    prepared = [world.objects[n] for n in (MIXING_BOWL, COOKIE_SHEET) if n in world.objects]
    return not any(o.nonempty for o in prepared) and not world.oven_contents


def _restock(ing: str, ctx: PlanContext) -> MotionOp:
    """mise_en_place of what is still unused, e.g. after the simulator was restarted."""
    todo = [ing] + [i for i in ctx.unused_ingredients if i != ing]
    return _mise_op(todo, ctx.consistencies)


def motion_model(bp: BakingPrimitive, world: WorldView, ctx: PlanContext) -> tuple[list[MotionOp], frozenset]:
    """Motion operators available for bp in this world state, and its goal in world terms."""
    d = ctx.defaults
    a = bp.args
    params = bp.parameters
    name = bp.name
    if name == 'mise_en_place':
        ings = [norm_name(i) for i in a.get('ingredients', ())]
        op = _mise_op(ings, ctx.consistencies)
        goal = frozenset({('mise_done',)})
        return [MotionOp(op.motion, replace(op.strips, add=op.strips.add | goal))], goal
    if name == 'pour':
        ing = norm_name(_arg(a, 'ingredient'))
        dst = norm_name(_arg(a, 'destination', MIXING_BOWL))
        orient = next_orientation(d.grasp_orientations, ctx.failed_orientations, ctx.attempt)
        p = _with_defaults(params, [Param.number('pouring_angle_max', d.pouring_angle_max_rad, 'rad', 'default'),
                                    Param.number('pouring_duration', d.pouring_duration_s, 's', 'default')])
        p = _within_bridge_tilt(_override(p, Param.symbol('grasp_orientation', orient, 'planner')))
        ops = [MotionOp(MotionPrimitive('pour', ing, dst, p),
                        Strips(pre=frozenset({('present', ing)}), add=frozenset({('contains', dst, ing)})))]
        if _world_was_reset(ing, world):
            ops.append(_restock(ing, ctx))
        return ops, frozenset({('contains', dst, ing)})
    if name == 'mix':
        c = norm_name(_arg(a, 'container', MIXING_BOWL))
        by = params_by_name(params)
        radius = by['radius_fraction_max'].numeric if 'radius_fraction_max' in by else None
        radius = d.mix_radius_fraction_max if radius is None else radius
        radius *= d.retry_radius_scale ** ctx.tighter  # another approach: a tighter circle on retries
        p = _with_defaults(params, [Param.symbol('motion', d.mix_motion, 'default'),
                                    Param.number('repetitions', d.mix_repetitions, '1', 'default')])
        src = by['radius_fraction_max'].source if 'radius_fraction_max' in by else 'default'
        p = _override(p, Param.number('radius_fraction_max', round(radius, 4), '1',
                                      src if ctx.tighter == 0 else f'{src};retry{ctx.tighter}'))
        return [MotionOp(MotionPrimitive('mix', c, '', p), Strips(add=frozenset({('mixed', c)})))], \
            frozenset({('mixed', c)})
    if name == 'scrape':
        src = norm_name(_arg(a, 'source', MIXING_BOWL))
        dst = norm_name(_arg(a, 'destination', COOKIE_SHEET))
        goal = frozenset({('transferred', src, dst)})
        return [MotionOp(MotionPrimitive('scrape', src, dst, tuple(params)), Strips(add=goal))], goal
    if name in ('preheat', 'bake'):
        temp = _num(_arg(a, 'temperature_c', None))
        if temp is None:
            by = params_by_name(params)
            temp = by['temperature_c'].numeric if 'temperature_c' in by else None
        if temp is None and name == 'bake' and world.oven_setpoint_c > 0:
            temp = world.oven_setpoint_c
        if temp is None:
            temp = d.bake_temperature_c
        hot = ('oven_at', _temp_key(temp, d))
        t_param = Param.number('temperature_c', temp, 'degC',
                               'recipe' if _num(_arg(a, 'temperature_c', None)) is not None else 'default')
        preheat = MotionOp(MotionPrimitive('preheat', OVEN, '', _override(
            tuple(p for p in params if p.name not in ('duration',)), t_param)), Strips(add=frozenset({hot})))
        if name == 'preheat':
            return [preheat], frozenset({hot})
        c = norm_name(_arg(a, 'container', COOKIE_SHEET))
        dur = _num(_arg(a, 'duration_s', None))
        p = _override(tuple(params), t_param)
        p = _with_defaults(p, [Param.number('duration', d.bake_duration_s if dur is None else dur, 's',
                                            'default' if dur is None else 'recipe')])
        bake = MotionOp(MotionPrimitive('bake', c, OVEN, p),
                        Strips(pre=frozenset({hot}), add=frozenset({('baked', c)})))
        return [bake, preheat], frozenset({('baked', c)})
    if name in CUT_FAMILY:
        ing = norm_name(_arg(a, 'ingredient'))
        p = _with_defaults(params, [Param.symbol('position', d.cut_position, 'default'),
                                    Param.number('repetitions', d.cut_repetitions, '1', 'default'),
                                    Param.symbol('tool', d.cut_tool, 'default')])
        bridge_name = 'cut' if name in ('chop', 'mince') else name
        ops = [MotionOp(MotionPrimitive(bridge_name, ing, '', p),
                        Strips(pre=frozenset({('present', ing)}), add=frozenset({(name + '_done', ing)})))]
        if _world_was_reset(ing, world):
            ops.append(_restock(ing, ctx))
        return ops, frozenset({(name + '_done', ing)})
    if name == 'sprinkle':
        ing = norm_name(_arg(a, 'ingredient'))
        dst = norm_name(_arg(a, 'destination', COOKIE_SHEET))
        ops = [MotionOp(MotionPrimitive('sprinkle', ing, dst, _within_bridge_tilt(params, sprinkle=True)),
                        Strips(pre=frozenset({('present', ing)}), add=frozenset({('contains', dst, ing)})))]
        if _world_was_reset(ing, world):
            ops.append(_restock(ing, ctx))
        return ops, frozenset({('contains', dst, ing)})
    if name == 'grease':
        c = norm_name(_arg(a, 'container', COOKIE_SHEET))
        return [MotionOp(MotionPrimitive('grease', c, '', tuple(params)),
                         Strips(add=frozenset({('greased', c)})))], frozenset({('greased', c)})
    if name == 'place':
        obj = norm_name(_arg(a, 'object'))
        dst = norm_name(_arg(a, 'destination'))
        goal = frozenset({('at', obj, dst)})
        return [MotionOp(MotionPrimitive('place', obj, dst, tuple(params)), Strips(add=goal))], goal
    if name == 'drain':
        ing = norm_name(_arg(a, 'ingredient'))
        dst = norm_name(_arg(a, 'destination', ''))
        return [MotionOp(MotionPrimitive('drain', ing, dst, tuple(params)),
                         Strips(add=frozenset({('drained', ing)})))], frozenset({('drained', ing)})
    if name in ('cool', 'refrigerate', 'wait'):
        dur = _num(_arg(a, 'duration_s', None))
        default = d.wait_duration_s if name == 'wait' else d.cool_duration_s
        p = _with_defaults(params, [Param.number('duration', default if dur is None else dur, 's',
                                                 'default' if dur is None else 'recipe')])
        obj = norm_name(_arg(a, 'object', '')) if name != 'wait' else ''
        goal = frozenset({(name + '_done', obj)})
        return [MotionOp(MotionPrimitive(name, obj, '', p), Strips(add=goal))], goal
    # A primitive the planner has no motion model for: send it as is, the bridge decides.
    goal = frozenset({(name + '_done',)})
    target = norm_name(_arg(a, 'ingredient', _arg(a, 'object', _arg(a, 'container', ''))))
    return [MotionOp(MotionPrimitive(name, target, norm_name(_arg(a, 'destination', '')), tuple(params)),
                     Strips(add=goal))], goal


def next_orientation(orientations: Sequence[str], failed: Sequence[str], attempt: int) -> str:
    """The grasp orientation to try: the first not yet failed (cycling once all failed)."""
    order = list(orientations) or ['12']
    for o in order:
        if o not in failed:
            return o
    return order[attempt % len(order)]


def search(facts: frozenset, ops: Sequence[MotionOp], goal: frozenset, max_depth: int = 4) -> list[MotionOp] | None:
    """Breadth-first STRIPS search: the shortest op sequence from facts to goal (each op once)."""
    if goal <= facts:
        return []
    frontier: deque = deque([(facts, ())])
    while frontier:
        state, used = frontier.popleft()
        if len(used) >= max_depth:
            continue
        for i, op in enumerate(ops):
            if i in used or not op.strips.applicable(state):
                continue
            nxt = op.strips.apply(state)
            path = used + (i,)
            if goal <= nxt:
                return [ops[j] for j in path]
            frontier.append((nxt, path))
    return None


def plan_motions(bp: BakingPrimitive, world: WorldView, ctx: PlanContext | None = None) -> MotionPlan:
    """Plan the motion primitives of bp from the current world state (BakeBot 4.4 steps 1-3)."""
    ctx = ctx or PlanContext()
    ops, goal = motion_model(bp, world, ctx)
    facts = world_facts(world, ctx.defaults)
    found = search(facts, ops, goal)
    if found is None:
        missing = set().union(*(op.strips.missing(facts) for op in ops)) if ops else set()
        return MotionPlan(None, f'no motion plan for {bp.describe()}: missing {describe_facts(missing)}')
    if not found:
        return MotionPlan((), f'goal {describe_facts(goal)} already holds in the world state')
    return MotionPlan(tuple(op.motion for op in found),
                      ' -> '.join(op.motion.describe() for op in found))


def make_baking_primitive(name: str, args: Mapping[str, Any], parameters: Iterable[Param] = ()) -> BakingPrimitive:
    """A baking primitive of the plan."""
    return BakingPrimitive(name, dict(args), tuple(parameters))


def recipe_parameters(name: str, args: Mapping[str, Any]) -> tuple[Param, ...]:
    """The recipe's own numbers for a plan action (temperature_c in degC, duration in s)."""
    out: list[Param] = []
    t = _num(args.get('temperature_c'))
    if t is not None:
        out.append(Param.number('temperature_c', t, 'degC', 'recipe'))
    dur = _num(args.get('duration_s', args.get('duration')))
    if dur is not None:
        out.append(Param.number('duration', dur, 's', 'recipe'))
    return tuple(out)


def retry_context(ctx: PlanContext, failed: MotionPrimitive | None, reason: str = '') -> PlanContext:
    """Context for the next attempt after failed (records a failed grasp orientation; a mix that spilled,
    left the bowl or failed otherwise is retried on a tighter circle, one that only did not mix yet
    (the bridge's 'not mixed: ...') on the same circle: stirring on mixes, a tighter circle mixes less)."""
    failed_o = ctx.failed_orientations
    if failed is not None and failed.param('grasp_orientation') is not None:
        failed_o = failed_o + (failed.param('grasp_orientation').value,)
    not_mixed = failed is not None and failed.primitive == 'mix' and reason.startswith('not mixed')
    return replace(ctx, attempt=ctx.attempt + 1, failed_orientations=failed_o,
                   tighter=ctx.tighter + (0 if not_mixed else 1))
