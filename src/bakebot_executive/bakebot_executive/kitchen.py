"""Kitchen state/action space (BakeBot section 4.1, extended with the AKG action cores).

Everything here is pure: `KitchenState` is immutable, `available_actions(state, options)` lists what
may be done next and `apply(state, action)` returns the successor state.  The text-dependent parts of
an action (which ingredients a sentence mentions, its temperature and duration) come in through
`ActionOptions`, so this module knows nothing about language.

BakeBot's rules:
  * pour(i, bowl) for each unused (mise en place) ingredient i;
  * mix(bowl) if the mixing bowl is non-empty;
  * scrape(bowl, sheet) if the mixing bowl is non-empty;
  * preheat(oven) if the oven is empty (and not already at that temperature);
  * bake(sheet) if the oven is empty and the cookie sheet is non-empty.
AKG extensions: cut/slice/dice/halve/quarter/julienne with prior tasks (dice needs julienne needs
slice, quarter needs halve), peel/core, sprinkle/drain, place, cool/refrigerate/wait, grease, and
`human` (no robot primitive: ask a person).
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Iterable, Mapping

MIXING_BOWL = 'mixing_bowl'
COOKIE_SHEET = 'cookie_sheet'
OVEN = 'oven'
CUTTING_BOARD = 'cutting_board'
TABLE = 'table'

#: Cutting-type primitives and the prior task each one requires (AKG `requiresPriorTask`).
CUT_PRIOR: dict[str, str | None] = {
    'cut': None, 'slice': None, 'halve': None,
    'julienne': 'slice', 'dice': 'julienne', 'quarter': 'halve',
}
PREP_OPS = ('peel', 'core', 'drain')
INGREDIENT_ONLY = tuple(CUT_PRIOR) + PREP_OPS

#: Every primitive of the plan contract, in a fixed order (used for feature descriptors).
PRIMITIVES = ('pour', 'mix', 'scrape', 'preheat', 'bake', 'cut', 'slice', 'dice', 'halve', 'quarter',
              'julienne', 'peel', 'core', 'grease', 'place', 'sprinkle', 'drain', 'cool',
              'refrigerate', 'wait', 'human')

#: The AKG action core each primitive belongs to (AKG paper, Table 2), normalized to lowercase.
PRIMITIVE_CORE: dict[str, str | None] = {
    'pour': 'pouring', 'sprinkle': 'pouring', 'drain': 'pouring',
    'mix': 'mixing',
    'scrape': 'pouring',
    'cut': 'cutting', 'slice': 'cutting', 'dice': 'cutting', 'halve': 'cutting',
    'quarter': 'cutting', 'julienne': 'cutting',
    'peel': 'preparing', 'core': 'preparing', 'grease': 'preparing',
    'place': 'pickandplace',
    'preheat': 'cookandcool', 'bake': 'cookandcool', 'cool': 'cookandcool',
    'refrigerate': 'cookandcool', 'wait': None, 'human': None,
}


@dataclass(frozen=True)
class Action:
    """One plan action: a primitive name and its arguments (sorted key/value pairs)."""

    primitive: str
    args: tuple[tuple[str, object], ...] = ()

    @staticmethod
    def make(primitive: str, **args: object) -> 'Action':
        """Build an action, dropping arguments whose value is None."""
        if primitive not in PRIMITIVES:
            raise ValueError(f"unknown primitive '{primitive}'")
        return Action(primitive, tuple(sorted((k, v) for k, v in args.items() if v is not None)))

    @property
    def arg(self) -> dict[str, object]:
        """The arguments as a dict."""
        return dict(self.args)

    def signature(self) -> tuple:
        """What exact-match evaluation compares: primitive and args (free text of `human` excluded)."""
        if self.primitive == 'human':
            return ('human',)
        return (self.primitive, self.args)

    def __str__(self) -> str:
        if self.primitive == 'human':
            return f"human({self.arg.get('verb', '')})"
        return f"{self.primitive}({', '.join(f'{k}={v}' for k, v in self.args)})"


@dataclass(frozen=True)
class KitchenState:
    """The kitchen (BakeBot S_k): mise en place, mixing bowl, cookie sheet, oven, board, devices."""

    unused: tuple[str, ...] = ()                 # ingredients still in their own labelled bowls
    bowl: tuple[str, ...] = ()                   # mixing bowl contents, in pouring order
    bowl_mixed: bool = False                     # mixed since the last addition
    sheet: tuple[str, ...] = ()                  # cookie sheet contents
    sheet_greased: bool = False
    sheet_baked: bool = False
    oven_temp_c: float | None = None             # None: oven off
    oven_contents: tuple[str, ...] = ()          # bake includes taking the sheet out again
    board: tuple[str, ...] = ()                  # ingredients worked on the cutting board
    ops: frozenset[tuple[str, str]] = frozenset()  # (ingredient, op) done: ('apple', 'slice'), ...
    aside: frozenset[tuple[str, str]] = frozenset()  # (object, destination) placed
    cooled: tuple[str, ...] = ()                 # objects cooled / refrigerated
    all_ingredients: tuple[str, ...] = field(default=(), compare=False)

    @staticmethod
    def initial(ingredients: Iterable[str]) -> 'KitchenState':
        """Mise en place: every ingredient in its own bowl, everything else empty and cold."""
        names: list[str] = []
        for name in ingredients:
            if not isinstance(name, str) or not name:
                raise ValueError(f'bad ingredient name {name!r}')
            if name not in names:
                names.append(name)
        return KitchenState(unused=tuple(names), all_ingredients=tuple(names))

    def done(self, ingredient: str, op: str) -> bool:
        """True if `op` (slice, peel, ...) was already applied to `ingredient`."""
        return (ingredient, op) in self.ops

    def to_dict(self) -> dict:
        """JSON-friendly view of the state."""
        return {
            'unused': list(self.unused), 'mixing_bowl': list(self.bowl), 'bowl_mixed': self.bowl_mixed,
            'cookie_sheet': list(self.sheet), 'sheet_greased': self.sheet_greased,
            'sheet_baked': self.sheet_baked, 'oven_temp_c': self.oven_temp_c,
            'oven_contents': list(self.oven_contents), 'cutting_board': list(self.board),
            'ops': sorted(f'{i}:{o}' for i, o in self.ops),
            'placed': sorted(f'{o}->{d}' for o, d in self.aside), 'cooled': list(self.cooled),
        }


@dataclass(frozen=True)
class ActionOptions:
    """Sentence-derived choices: mentioned ingredients and the numbers the text gives."""

    mentioned: tuple[str, ...] = ()       # ingredients the sentence refers to (any state)
    temperature_c: float | None = None
    duration_s: float | None = None
    human: Mapping[str, str] | None = None  # {instruction, verb, reason} for the human action


_POWDER_OR_LIQUID = frozenset('''flour sugar soda powder salt cocoa cinnamon nutmeg ginger allspice cloves
spice spices cornstarch cornmeal yeast bran oats semolina milk buttermilk water oil juice extract essence
syrup honey molasses cream yogurt eggs whites yolk yolks vinegar sauce puree applesauce'''.split())


def cuttable(ingredient: str) -> bool:
    """Only solids can be cut, peeled or cored (powders and liquids cannot; AKG consistency)."""
    parts = ingredient.split('_')
    return parts[-1] not in _POWDER_OR_LIQUID and parts[0] not in ('ground',)


def cool_target(state: KitchenState) -> str | None:
    """What cool/refrigerate act on: the sheet once it holds food, else a non-empty bowl."""
    if state.sheet:
        return COOKIE_SHEET
    if state.bowl:
        return MIXING_BOWL
    return None


def sprinkle_destination(state: KitchenState) -> str:
    """Sprinkling tops whatever is on the sheet, else goes into the mixing bowl."""
    return COOKIE_SHEET if state.sheet else MIXING_BOWL


# --- constructors (also used to expand gold annotations, so gold and predictions agree) ----------

def pour(ingredient: str) -> Action:
    return Action.make('pour', ingredient=ingredient, destination=MIXING_BOWL)


def mix() -> Action:
    return Action.make('mix', container=MIXING_BOWL)


def scrape() -> Action:
    return Action.make('scrape', source=MIXING_BOWL, destination=COOKIE_SHEET)


def preheat(temperature_c: float) -> Action:
    return Action.make('preheat', temperature_c=_num(temperature_c))


def bake(state: KitchenState, duration_s: float | None, temperature_c: float | None = None) -> Action:
    temp = temperature_c if temperature_c is not None else state.oven_temp_c
    return Action.make('bake', container=COOKIE_SHEET, duration_s=_num(duration_s),
                       temperature_c=_num(temp))


def grease() -> Action:
    return Action.make('grease', container=COOKIE_SHEET)


def ingredient_op(primitive: str, ingredient: str) -> Action:
    return Action.make(primitive, ingredient=ingredient)


def sprinkle(state: KitchenState, ingredient: str) -> Action:
    return Action.make('sprinkle', ingredient=ingredient, destination=sprinkle_destination(state))


def place(obj: str, destination: str) -> Action:
    return Action.make('place', object=obj, destination=destination)


def cool(state: KitchenState, primitive: str = 'cool', duration_s: float | None = None) -> Action:
    return Action.make(primitive, object=cool_target(state), duration_s=_num(duration_s))


def wait(duration_s: float) -> Action:
    return Action.make('wait', duration_s=_num(duration_s))


def human(instruction: str = '', verb: str = '', reason: str = '') -> Action:
    return Action.make('human', instruction=instruction, verb=verb, reason=reason)


def _num(value: float | None) -> float | int | None:
    if value is None:
        return None
    v = float(value)
    return int(round(v)) if abs(v - round(v)) < 1e-6 else round(v, 1)


# --- preconditions ------------------------------------------------------------------------------

def applicable(state: KitchenState, action: Action) -> bool:
    """STRIPS-style precondition of `action` in `state`."""
    p, a = action.primitive, action.arg
    if p == 'pour':
        return a.get('ingredient') in state.unused
    if p in ('mix', 'scrape'):
        return bool(state.bowl)
    if p == 'preheat':
        return not state.oven_contents and a.get('temperature_c') is not None \
            and state.oven_temp_c != a.get('temperature_c')
    if p == 'bake':
        return not state.oven_contents and bool(state.sheet)
    if p == 'grease':
        return not state.sheet and not state.sheet_greased
    if p in CUT_PRIOR:
        ing = a.get('ingredient')
        prior = CUT_PRIOR[p]
        return ing in state.unused and cuttable(ing) and not state.done(ing, p) and \
            (prior is None or state.done(ing, prior))
    if p in ('peel', 'core', 'drain'):
        ing = a.get('ingredient')
        return ing in state.unused and not state.done(ing, p) and (p == 'drain' or cuttable(ing))
    if p == 'sprinkle':
        return a.get('ingredient') in state.unused
    if p == 'place':
        obj, dest = a.get('object'), a.get('destination')
        if (obj, dest) in state.aside:
            return False
        if obj == MIXING_BOWL:
            return bool(state.bowl)
        if obj == COOKIE_SHEET:
            return bool(state.sheet)
        return obj in state.unused
    if p in ('cool', 'refrigerate'):
        return True
    if p == 'wait':
        return a.get('duration_s') is not None
    if p == 'human':
        return True
    return False


def why_not(state: KitchenState, action: Action) -> str:
    """A person-readable reason why `action` is not applicable in `state` ('' if it is)."""
    if applicable(state, action):
        return ''
    p, a = action.primitive, action.arg
    ing = a.get('ingredient') if p != 'place' else a.get('object')
    if ing is not None and ing not in state.all_ingredients and ing not in (MIXING_BOWL, COOKIE_SHEET):
        return f"'{ing}' is not an ingredient of this recipe ({', '.join(state.all_ingredients)})"
    if p in ('pour', 'sprinkle') or p in INGREDIENT_ONLY:
        if ing not in state.unused:
            return f"'{ing}' is no longer in its own bowl (already used)"
        if p in CUT_PRIOR and CUT_PRIOR[p] and not state.done(ing, CUT_PRIOR[p]):
            return f"{p} needs {CUT_PRIOR[p]}({ing}) first"
        if not cuttable(ing):
            return f"'{ing}' is a powder or a liquid: it cannot be cut, peeled or cored"
        return f'{p}({ing}) was already done'
    if p in ('mix', 'scrape'):
        return 'the mixing bowl is empty'
    if p == 'preheat':
        if a.get('temperature_c') is None:
            return 'preheat needs a temperature'
        return 'the oven is already at that temperature'
    if p == 'bake':
        return 'nothing on the cookie sheet to bake (and nothing in the mixing bowl to scrape onto it)'
    if p == 'grease':
        return 'the cookie sheet already holds food or is already greased'
    if p == 'place':
        return f"nothing to place: {a.get('object')} is empty, or it was already placed there"
    if p == 'wait':
        return 'wait needs a duration'
    return 'not applicable'


def available_actions(state: KitchenState, options: ActionOptions = ActionOptions()) -> list[Action]:
    """actions(S_k): every applicable action given the sentence's options, in a stable order."""
    out: list[Action] = [pour(i) for i in state.unused]
    if state.bowl:
        out += [mix(), scrape()]
    if options.temperature_c is not None:
        out.append(preheat(options.temperature_c))
    if state.sheet:
        out.append(bake(state, options.duration_s, options.temperature_c))
    out.append(grease())
    mentioned_unused = [i for i in options.mentioned if i in state.unused]
    for ing in mentioned_unused:
        out += [ingredient_op(p, ing) for p in INGREDIENT_ONLY]
        out.append(sprinkle(state, ing))
        out.append(place(ing, CUTTING_BOARD))
    out += [place(MIXING_BOWL, TABLE), place(COOKIE_SHEET, TABLE)]
    for p in ('cool', 'refrigerate'):
        out.append(cool(state, p, None))
        if options.duration_s is not None:
            out.append(cool(state, p, options.duration_s))
    if options.duration_s is not None:
        out.append(wait(options.duration_s))
    h = options.human or {}
    out.append(human(h.get('instruction', ''), h.get('verb', ''), h.get('reason', '')))
    return [a for a in out if applicable(state, a)]


# --- effects ------------------------------------------------------------------------------------

def apply(state: KitchenState, action: Action) -> KitchenState:
    """Successor state; raises ValueError when the precondition does not hold."""
    if not applicable(state, action):
        raise ValueError(f'{action} is not applicable in this state')
    p, a = action.primitive, action.arg
    if p == 'pour':
        ing = a['ingredient']
        return replace(state, unused=_without(state.unused, ing), bowl=state.bowl + (ing,),
                       bowl_mixed=False, board=_without(state.board, ing))
    if p == 'mix':
        return replace(state, bowl_mixed=True)
    if p == 'scrape':
        return replace(state, sheet=state.sheet + state.bowl, bowl=(), bowl_mixed=False,
                       sheet_baked=False)
    if p == 'preheat':
        return replace(state, oven_temp_c=a['temperature_c'])
    if p == 'bake':
        temp = a.get('temperature_c', state.oven_temp_c)
        return replace(state, sheet_baked=True, oven_temp_c=temp)
    if p == 'grease':
        return replace(state, sheet_greased=True)
    if p in CUT_PRIOR or p in ('peel', 'core', 'drain'):
        ing = a['ingredient']
        board = state.board if ing in state.board or p == 'drain' else state.board + (ing,)
        return replace(state, ops=state.ops | {(ing, p)}, board=board)
    if p == 'sprinkle':
        ing, dest = a['ingredient'], a['destination']
        if dest == COOKIE_SHEET:
            return replace(state, unused=_without(state.unused, ing), sheet=state.sheet + (ing,))
        return replace(state, unused=_without(state.unused, ing), bowl=state.bowl + (ing,),
                       bowl_mixed=False)
    if p == 'place':
        obj, dest = a['object'], a['destination']
        board = state.board + (obj,) if dest == CUTTING_BOARD and obj not in state.board else state.board
        return replace(state, aside=state.aside | {(obj, dest)}, board=board)
    if p in ('cool', 'refrigerate'):
        obj = a.get('object')
        return replace(state, cooled=state.cooled + ((obj,) if obj else ()))
    return state  # wait, human: no change to the modelled kitchen


def implied_steps(state: KitchenState, action: Action) -> list[Action]:
    """Steps the STRIPS preconditions of `action` imply when the text leaves them out.

    bake with food in the working vessel and an empty sheet: scrape first; bake at T with the oven
    not at T: preheat(T) first; AKG `requiresPriorTask` of the cutting groups (dice needs julienne
    needs slice, quarter needs halve).  Empty when nothing is implied (the action is applicable as
    it is, and a bake's temperature is the oven's) or when nothing makes it applicable.
    """
    p, a = action.primitive, action.arg
    out: list[Action] = []
    st = state
    if p == 'bake':
        if not st.sheet and st.bowl:
            out.append(scrape())
            st = apply(st, out[-1])
        temp = a.get('temperature_c')
        if temp is not None and st.oven_temp_c != temp and not st.oven_contents:
            out.append(preheat(temp))
            st = apply(st, out[-1])
    elif p in CUT_PRIOR:
        chain = []
        prior = CUT_PRIOR[p]
        while prior is not None and not st.done(a.get('ingredient'), prior):
            chain.append(prior)
            prior = CUT_PRIOR[prior]
        for q in reversed(chain):
            step = ingredient_op(q, a['ingredient'])
            if not applicable(st, step):
                return []
            out.append(step)
            st = apply(st, step)
    return out if applicable(st, action) else []


def with_implied(state: KitchenState, action: Action) -> list[Action]:
    """`action` preceded by its implied steps; [] when it cannot be made applicable."""
    steps = implied_steps(state, action)
    if steps or applicable(state, action):
        return steps + [action]
    return []


def close_plan(state: KitchenState, actions: Iterable[Action]) -> tuple[Action, ...]:
    """`actions` with the implied steps inserted (see `implied_steps`); ValueError if one still fails."""
    out: list[Action] = []
    st = state
    for action in actions:
        for step in implied_steps(st, action):
            st = apply(st, step)
            out.append(step)
        st = apply(st, action)
        out.append(action)
    return tuple(out)


def run(state: KitchenState, actions: Iterable[Action]) -> KitchenState:
    """Apply a sequence of actions."""
    for action in actions:
        state = apply(state, action)
    return state


def _without(items: tuple[str, ...], item: str) -> tuple[str, ...]:
    return tuple(x for x in items if x != item)
