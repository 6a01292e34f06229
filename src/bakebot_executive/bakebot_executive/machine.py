"""Plan assembly (BakeBot 4.3): the inferred plan -> a sequential state machine of baking primitives.

``assemble(plan, parsed, resolutions, config)`` turns the inference half's ``RecipePlan.to_dict()``
into an :class:`AssembledPlan`: a ``mise_en_place`` step for the recipe's ingredients, then one step
per plan action. A step is a robot baking primitive (STRIPS model + AKG and recipe parameters) or a
*user-interaction* state when no primitive exists (plan primitive ``human``, a primitive the robot
lacks or the bridge reported unsupported, or a verb the AKG does not know).

``build_machine(plan)`` makes a python-statemachine ``StateMachine`` class with one state per step
(``step_<i>``; robot steps also get ``help_<i>`` for the human fallback), and the final states
done / failed / aborted / canceled. Events: start, advance, ask_human, fail, abort, cancel.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping, Sequence

from statemachine import State, StateMachine

from . import kitchen as K
from .ports import CallStatus, Resolution
from .settings import param
from .primitives import (BakingPrimitive, CUT_FAMILY, FIXED_OBJECTS, HUMAN, Param, ROBOT_PRIMITIVES,
                         make_baking_primitive, norm_name, recipe_parameters)

ROBOT = 'robot'
MISE_EN_PLACE = 'mise_en_place'
INGREDIENT_PRIMITIVES = ('pour', 'sprinkle', 'drain', 'peel', 'core') + CUT_FAMILY
#: primitives that are no motion, and the AKG class of the non-action verbs they carry out: "let stand
#: 10 minutes" has no action core, and the AKG says why (waiting), so the robot waits rather than a person
NON_ACTION_PRIMITIVES = {'wait': 'Waiting'}


@dataclass(frozen=True)
class AssemblyConfig:
    """What the robot can do, as configured."""

    robot_primitives: tuple[str, ...] = param(ROBOT_PRIMITIVES, 'plan primitives the robot has motion primitives for')
    human_on_akg_none: bool = param(True, 'ask a person for actions whose verb the AKG does not know (match_kind none)')
    unsupported: frozenset = frozenset()   # primitives the bridge reported unsupported at run time
    consistency: bool = param(True, 'send consistency_<ingredient> (AKG) with mise_en_place',
                              name='mise_en_place_consistency')


@dataclass(frozen=True)
class Step:
    """One state of the sequential machine."""

    index: int
    sentence_index: int            # -1 for the mise en place step
    sentence: str
    primitive: str                 # the plan primitive (pour, mix, ..., human)
    args: Mapping[str, Any]
    kind: str                      # robot | human
    baking: BakingPrimitive
    verb: str = ''
    verb_index: int | None = None
    akg_core: str = ''
    match_kind: str = ''
    reason: str = ''               # why a person is asked (human steps)
    instruction: str = ''          # what a person is asked to do

    @property
    def parameters(self) -> tuple[Param, ...]:
        """AKG + recipe parameters of the step."""
        return self.baking.parameters

    @property
    def state_id(self) -> str:
        """Id of the step's state in the machine."""
        return f'step_{self.index}' if self.kind == ROBOT else f'help_{self.index}'


@dataclass(frozen=True)
class AssembledPlan:
    """The executable plan."""

    recipe_id: str
    steps: tuple[Step, ...]
    ingredients: tuple[str, ...]
    consistencies: Mapping[str, str] = field(default_factory=dict)
    sentence_total: int = 0

    @property
    def initial_state(self) -> K.KitchenState:
        """The kitchen after the mise en place (kitchen.py's model, as in plan inference)."""
        return K.KitchenState.initial(self.ingredients)

    def summary(self) -> list[str]:
        """One line per step."""
        return [f'{s.index}: [{s.kind}] {s.baking.describe()}' + (f' - {s.reason}' if s.reason else '')
                for s in self.steps]


_POUR = frozenset({'pouring_angle_min', 'pouring_angle_max', 'pouring_duration', 'consistency', 'destination'})
_CUT = frozenset({'tool', 'position', 'repetitions', 'motion'})
#: Which AKG parameters each bridge primitive understands (PARAMS.md); the others stay off its goal.
RELEVANT_PARAMETERS: dict[str, frozenset] = {
    'pour': _POUR, 'sprinkle': _POUR, 'drain': frozenset({'tool', 'destination', 'duration'}),
    'mix': frozenset({'motion', 'radius_fraction_min', 'radius_fraction_max', 'repetitions', 'tool'}),
    **{c: _CUT for c in CUT_FAMILY},
    'preheat': frozenset({'temperature_c'}), 'bake': frozenset({'temperature_c', 'duration'}),
    'cool': frozenset({'temperature_c', 'duration'}), 'refrigerate': frozenset({'temperature_c', 'duration'}),
    'wait': frozenset({'duration'}), 'scrape': frozenset({'tool'}), 'grease': frozenset({'tool'}),
    'place': frozenset({'destination', 'object'}),
}


#: The AKG action core each plan primitive belongs to (substring of ResolveAction.action_core, lowercase).
PRIMITIVE_CORES: dict[str, tuple[str, ...]] = {
    'pour': ('pour', 'prepar'), 'sprinkle': ('pour', 'prepar'), 'drain': ('pour', 'prepar'),
    'mix': ('mix',), **{c: ('cut',) for c in CUT_FAMILY}, 'peel': ('cut', 'prepar'), 'core': ('cut', 'prepar'),
    'preheat': ('cook',), 'bake': ('cook',), 'cool': ('cook',), 'refrigerate': ('cook',),
    'place': ('pick', 'place'), 'scrape': ('pick', 'place', 'pour'), 'grease': ('prepar',),
}


def core_fits(primitive: str, res: Resolution | None) -> bool:
    """True when res's action core is the one primitive belongs to."""
    if res is None or not res.matched:
        return False
    core = res.action_core.lower().replace(' ', '')
    return any(k in core for k in PRIMITIVE_CORES.get(primitive, ()))


def pick_resolution(primitive: str, v_index: int | None, sentence_index: int,
                    verbs: Mapping[int, Mapping[str, Any]], resolutions: Mapping[int, Resolution]
                    ) -> tuple[int | None, Resolution | None]:
    """The verb whose AKG resolution parametrises an action: its own verb, or when that verb's core does
    not fit the primitive ("Add sugar and beat": mix attributed to "add"), a verb of the same sentence
    whose core does."""
    own = resolutions.get(v_index) if v_index is not None else None
    if own is None or core_fits(primitive, own):
        return v_index, own
    for i, v in sorted(verbs.items()):
        if int(v.get('sentence_index', -1)) == sentence_index and core_fits(primitive, resolutions.get(i)):
            return i, resolutions[i]
    return v_index, own


def relevant_parameters(primitive: str, params: Iterable[Param]) -> tuple[Param, ...]:
    """The AKG parameters that apply to primitive (all of them for an unknown primitive)."""
    keep = RELEVANT_PARAMETERS.get(primitive)
    return tuple(p for p in params if (keep is None or p.name in keep) and str(p.value).strip() != '')


def _verbs_by_index(parsed: Mapping[str, Any]) -> dict[int, Mapping[str, Any]]:
    return {int(v.get('index', i)): v for i, v in enumerate(parsed.get('verbs', []) or [])}


def _verb_numbers(verb: Mapping[str, Any] | None) -> dict[str, float]:
    """temperature_c / duration_s from the verb's parsed arguments."""
    out: dict[str, float] = {}
    for a in (verb or {}).get('arguments', []) or []:
        if a.get('value') is None or not a.get('has_value', True):  # parser dicts: value None = no value
            continue
        unit, role = a.get('unit', ''), a.get('role', '')
        if unit == 'degC' or role == 'temperature':
            out.setdefault('temperature_c', float(a.get('value', 0.0)))
        elif unit == 's' or role == 'duration':
            out.setdefault('duration_s', float(a.get('value', 0.0)))
    return out


def plan_ingredients(plan: Mapping[str, Any]) -> list[str]:
    """Ingredient names the plan acts on, in first-use order (plus the plan's own list, if any)."""
    names: list[str] = []

    def add(x: Any) -> None:
        n = norm_name(x) if isinstance(x, str) else ''
        if n and n not in names and n not in FIXED_OBJECTS:
            names.append(n)

    for s in plan.get('sentences', []) or []:
        for act in s.get('actions', []) or []:
            if act.get('primitive') in INGREDIENT_PRIMITIVES:
                add((act.get('args') or {}).get('ingredient', ''))
    for x in plan.get('ingredients', []) or []:
        add(x if isinstance(x, str) else (x or {}).get('name', ''))
    return names


def assemble(plan: Mapping[str, Any], parsed: Mapping[str, Any] | None = None,
             resolutions: Mapping[int, Resolution] | None = None,
             config: AssemblyConfig | None = None, recipe_id: str = '') -> AssembledPlan:
    """Turn a RecipePlan dict into the executable step sequence."""
    cfg = config or AssemblyConfig()
    parsed = parsed or {}
    resolutions = resolutions or {}
    verbs = _verbs_by_index(parsed)
    sentences = list(plan.get('sentences', []) or [])
    ingredients = plan_ingredients(plan)
    consistencies: dict[str, str] = {}
    steps: list[Step] = []
    mise = make_baking_primitive(MISE_EN_PLACE, {'ingredients': tuple(ingredients)},
                                 [Param.symbol('ingredient', i, 'recipe') for i in ingredients])
    if ingredients:  # the bridge refuses a mise en place of nothing
        steps.append(Step(0, -1, 'mise en place: ' + ', '.join(ingredients), MISE_EN_PLACE,
                          {'ingredients': tuple(ingredients)}, ROBOT, mise,
                          instruction='lay out the ingredients in labelled bowls: ' + ', '.join(ingredients)))
    for s_pos, sent in enumerate(sentences):
        s_index = int(sent.get('index', s_pos))
        text = str(sent.get('text', ''))
        for act in sent.get('actions', []) or []:
            name = str(act.get('primitive', HUMAN) or HUMAN)
            args = dict(act.get('args') or {})
            v_index = act.get('verb_index')
            v_index = int(v_index) if isinstance(v_index, (int, float)) and v_index >= 0 else None
            v_index, res = pick_resolution(name, v_index, s_index, verbs, resolutions)
            verb = verbs.get(v_index) if v_index is not None else None
            lemma = str((verb or {}).get('lemma') or args.get('verb') or (res.verb if res else ''))
            for k, v in _verb_numbers(verb).items():
                args.setdefault(k, v)
            akg_params: tuple[Param, ...] = relevant_parameters(
                name, res.parameters if res is not None and res.status is CallStatus.OK else ())
            # the recipe's own numbers (temperature_c, duration) win over the AKG's defaults
            rec = recipe_parameters(name, args)
            params = rec + tuple(p for p in akg_params if p.name not in {q.name for q in rec})
            if name in ('pour', 'sprinkle') and res is not None and cfg.consistency:
                cons = next((p.value for p in akg_params if p.name == 'consistency'), '')
                # a solid the recipe pours (butter, cornflakes) sits in pieces in its mise-en-place bowl, as in
                # BakeBot: granular matter for the bridge, not a block for the cutting board
                if cons == 'solid':
                    cons = 'powder'
                if cons and args.get('ingredient'):
                    consistencies.setdefault(norm_name(args['ingredient']), cons)
            reason = ''
            if name == HUMAN:
                reason = str(args.get('reason') or 'no robot primitive for this instruction')
            elif name not in cfg.robot_primitives:
                reason = f"the robot has no '{name}' primitive"
            elif name in cfg.unsupported:
                reason = f"the bridge does not support '{name}'"
            elif cfg.human_on_akg_none and res is not None and res.status is CallStatus.OK \
                    and res.match_kind == 'none' and not (res.non_action and NON_ACTION_PRIMITIVES.get(name) == res.non_action):
                reason = f"the AKG has no action core for the verb '{lemma}'"
            kind = HUMAN if reason else ROBOT
            instruction = str(args.get('instruction') or text)
            steps.append(Step(len(steps), s_index, text, name, args, kind,
                              make_baking_primitive(name, args, params), lemma, v_index,
                              str(act.get('akg_core') or (res.action_core if res else '')),
                              res.match_kind if res else '', reason, instruction))
    return AssembledPlan(recipe_id or str(parsed.get('recipe_id', '')), tuple(steps), tuple(ingredients),
                         consistencies, len(sentences))


def build_machine(plan: AssembledPlan, listeners: Sequence[Any] = ()) -> StateMachine:
    """The sequential state machine of plan's steps (one class per plan), already in 'idle'."""
    attrs: dict[str, Any] = {'idle': State('idle', initial=True)}
    finals = {n: State(n, final=True) for n in ('done', 'failed', 'aborted', 'canceled')}
    attrs.update(finals)
    entry: list[State] = []     # the state each step starts in
    helpers: dict[int, State] = {}
    for s in plan.steps:
        if s.kind == ROBOT:
            robot = State(f'{s.index}: {s.baking.describe()}', value=f'step_{s.index}')
            attrs[f'step_{s.index}'] = robot
            entry.append(robot)
        helper = State(f'{s.index}: ask a person', value=f'help_{s.index}')
        attrs[f'help_{s.index}'] = helper
        helpers[s.index] = helper
        if s.kind != ROBOT:
            entry.append(helper)
    active = [attrs['idle']] + [attrs[k] for k in attrs if k.startswith(('step_', 'help_'))]
    nxt = entry + [finals['done']]
    advance = attrs['idle'].to(nxt[0], event='start')
    adv = None
    for i, s in enumerate(plan.steps):
        for st in ({entry[i], helpers[s.index]}):
            t = st.to(nxt[i + 1])
            adv = t if adv is None else adv | t
    attrs['start'] = advance
    attrs['advance'] = adv if adv is not None else attrs['idle'].to(finals['done'], event='advance')
    ask = None
    for s in plan.steps:
        if s.kind == ROBOT:
            t = attrs[f'step_{s.index}'].to(helpers[s.index])
            ask = t if ask is None else ask | t
    if ask is None:  # keep the event defined; a self-transition on idle is harmless
        ask = attrs['idle'].to.itself()
    attrs['ask_human'] = ask
    for ev, dst in (('fail', 'failed'), ('abort', 'aborted'), ('cancel', 'canceled')):
        group = None
        for st in active:
            t = st.to(finals[dst])
            group = t if group is None else group | t
        attrs[ev] = group
    cls = type(StateMachine)(f'RecipeMachine_{abs(hash(plan.recipe_id)) % 10**8}', (StateMachine,), attrs)
    return cls(listeners=list(listeners))


def kitchen_action(step: Step, state: K.KitchenState) -> K.Action | None:
    """The kitchen.py action a step performs in state; None when the kitchen has no rule for it
    (mise en place, a primitive it does not model, a preheat or wait without its number)."""
    a, p = step.args, step.primitive
    ing = norm_name(a.get('ingredient') or '')
    num = lambda k: a.get(k) if isinstance(a.get(k), (int, float)) and not isinstance(a.get(k), bool) else None  # noqa: E731
    if p == 'pour':
        return K.pour(ing)
    if p == 'mix':
        return K.mix()
    if p == 'scrape':
        return K.scrape()
    if p == 'preheat':
        return K.preheat(num('temperature_c')) if num('temperature_c') is not None else None
    if p == 'bake':
        return K.bake(state, num('duration_s'), num('temperature_c'))
    if p == 'grease':
        return K.grease()
    if p in CUT_FAMILY or p in K.PREP_OPS:
        return K.ingredient_op('cut' if p in ('chop', 'mince') else p, ing)
    if p == 'sprinkle':
        dst = norm_name(a.get('destination') or '')
        return K.sprinkle(state, ing) if dst not in (K.MIXING_BOWL, K.COOKIE_SHEET) else \
            K.Action.make('sprinkle', ingredient=ing, destination=dst)
    if p == 'place':
        return K.place(norm_name(a.get('object') or ''), norm_name(a.get('destination') or ''))
    if p in ('cool', 'refrigerate'):
        return K.cool(state, p, num('duration_s'))
    if p == 'wait':
        return K.wait(num('duration_s')) if num('duration_s') is not None else None
    if p == HUMAN:
        return K.human()
    return None


def precondition(step: Step, state: K.KitchenState) -> str:
    """Why step cannot run in state, by the kitchen's rules ('' = it can)."""
    action = kitchen_action(step, state)
    if action is None or (action.primitive == 'preheat' and state.oven_temp_c == action.arg['temperature_c']):
        return ''   # a preheat to the oven's temperature is a no-op for the motion planner
    return K.why_not(state, action)


def effects(step: Step, state: K.KitchenState) -> K.KitchenState:
    """The kitchen after step (unchanged when the kitchen has no rule, or its precondition did not hold)."""
    action = kitchen_action(step, state)
    if action is None or not K.applicable(state, action):
        return state
    return K.apply(state, action)


def iter_robot_primitives(plan: AssembledPlan) -> Iterable[str]:
    """Names of the robot baking primitives of plan."""
    return (s.primitive for s in plan.steps if s.kind == ROBOT)
