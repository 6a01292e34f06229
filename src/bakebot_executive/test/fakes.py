"""Fakes of the executive's ports (ports.py) for tests: deterministic, no ROS.

``FakeReasoner`` (a table of resolutions), ``FakeBridge`` (a tiny world, scripted failures; also the
world model of the fake bridge nodes) and ``FakeParser`` (a callable or a fixed dict). The test folder
is on sys.path (conftest.py); from elsewhere (tests/, bakebot_bench) add ``src/bakebot_executive/test`` first.
"""
from __future__ import annotations

from dataclasses import replace
import threading
from typing import Any, Callable, Mapping, Sequence

from bakebot_executive.ports import CallStatus, ParseOutcome, PrimitiveResult, PrimitiveStatus, Resolution
from bakebot_executive.primitives import MotionPrimitive, ObjectView, WorldView


class FakeReasoner:
    """Resolves verbs from a table {lemma: Resolution}; unknown verbs match 'none'."""

    def __init__(self, table: Mapping[str, Resolution] | None = None, available: bool = True) -> None:
        """Create with a table."""
        self.table = dict(table or {})
        self.up = available
        self.calls: list[tuple[str, str]] = []

    def available(self) -> bool:
        """Whether the fake is up."""
        return self.up

    def resolve(self, verb: str, obj: str = '', context: str = '') -> Resolution:
        """Look the verb up."""
        self.calls.append((verb, obj))
        if not self.up:
            return Resolution(CallStatus.UNAVAILABLE, verb=verb, error='service /akg/resolve_action not available')
        return self.table.get(verb, Resolution(CallStatus.OK, verb=verb, match_kind='none'))


class FakeBridge:
    """A scripted bridge: keeps a tiny world, fails primitives as scripted.

    script: {primitive name: [PrimitiveResult or PrimitiveStatus, ...]} consumed in order; when
    exhausted the primitive succeeds. unsupported: names answered 'unsupported primitive'.
    """

    def __init__(self, script: Mapping[str, Sequence[Any]] | None = None,
                 unsupported: Sequence[str] = (), available: bool = True) -> None:
        """Create the fake."""
        self.script = {k: list(v) for k, v in (script or {}).items()}
        self.unsupported = set(unsupported)
        self.up = available
        self.goals: list[MotionPrimitive] = []
        self.objects: dict[str, ObjectView] = {}
        self.oven_setpoint_c = 0.0
        self.world_reads = 0
        self.on_run: Callable[[MotionPrimitive], None] | None = None

    def available(self) -> bool:
        """Whether the fake is up."""
        return self.up

    def why_unavailable(self) -> str:
        """Reason the fake is down."""
        return '' if self.up else 'fake bridge down'

    def world_state(self) -> WorldView:
        """The fake world."""
        self.world_reads += 1
        if not self.up:
            return WorldView(status=CallStatus.UNAVAILABLE, error='fake bridge down')
        return WorldView(objects=dict(self.objects), oven_setpoint_c=self.oven_setpoint_c,
                         oven_temperature_c=self.oven_setpoint_c)

    def run_primitive(self, goal: MotionPrimitive, cancel: threading.Event | None = None,
                      on_feedback: Callable[[int, int, str, str], None] | None = None) -> PrimitiveResult:
        """Apply the goal to the fake world, or fail as scripted."""
        self.goals.append(goal)
        if self.on_run is not None:
            self.on_run(goal)
        if cancel is not None and cancel.is_set():
            return PrimitiveResult(PrimitiveStatus.CANCELED, 'canceled')
        if not self.up:
            return PrimitiveResult(PrimitiveStatus.UNAVAILABLE, 'fake bridge down')
        if goal.primitive in self.unsupported:
            return PrimitiveResult(PrimitiveStatus.UNSUPPORTED, f"unsupported primitive '{goal.primitive}'")
        queue = self.script.get(goal.primitive)
        if queue:
            item = queue.pop(0)
            res = item if isinstance(item, PrimitiveResult) else PrimitiveResult(item, f'scripted {item.value}')
            if not res.ok:
                return res
        if on_feedback is not None:
            on_feedback(0, 1, goal.primitive, '')
        self._apply(goal)
        return PrimitiveResult(PrimitiveStatus.SUCCEEDED, motion_steps_done=1)

    def _apply(self, g: MotionPrimitive) -> None:
        objs = self.objects
        if g.primitive == 'mise_en_place':
            objs.clear()
            for p in g.parameters:
                if p.name == 'ingredient':
                    objs[p.value] = ObjectView(p.value, 'ingredient_bowl', (p.value,), 10, 'table')
            objs['mixing_bowl'] = ObjectView('mixing_bowl', 'mixing_bowl', (), 0, 'table', 'raw')
            objs['cookie_sheet'] = ObjectView('cookie_sheet', 'cookie_sheet', (), 0, 'table', 'raw')
        elif g.primitive in ('pour', 'sprinkle') and g.target in objs:
            dst = objs.get(g.destination, ObjectView(g.destination))
            objs[g.destination] = replace(dst, contents=dst.contents + (g.target,), particle_count=dst.particle_count + 10)
            objs[g.target] = replace(objs[g.target], contents=(), particle_count=0)
        elif g.primitive == 'scrape' and g.target in objs:
            src = objs[g.target]
            dst = objs.get(g.destination, ObjectView(g.destination))
            objs[g.destination] = replace(dst, contents=dst.contents + src.contents,
                                          particle_count=dst.particle_count + src.particle_count)
            objs[g.target] = replace(src, contents=(), particle_count=0)
        elif g.primitive in ('mix', 'bake', 'grease') and g.target in objs:
            state = {'mix': 'mixed', 'bake': 'baked', 'grease': 'greased'}[g.primitive]
            objs[g.target] = replace(objs[g.target], state=state)
        elif g.primitive == 'preheat':
            p = g.param('temperature_c')
            self.oven_setpoint_c = p.numeric if p is not None and p.numeric is not None else 0.0


class FakeParser:
    """Parses with a callable text -> ParsedRecipe dict (or a fixed dict)."""

    def __init__(self, parse: Callable[[str, str], Mapping[str, Any]] | Mapping[str, Any],
                 available: bool = True) -> None:
        """Create the fake."""
        self._parse = parse
        self.up = available
        self.calls: list[str] = []

    def available(self) -> bool:
        """Whether the fake is up."""
        return self.up

    def parse(self, text: str, recipe_id: str = '', ingredients: Sequence[str] = ()) -> ParseOutcome:
        """Parse text."""
        self.calls.append(text)
        if not self.up:
            return ParseOutcome(CallStatus.UNAVAILABLE, error='service /recipe/parse not available')
        recipe = dict(self._parse(text, recipe_id) if callable(self._parse) else self._parse)
        if not recipe.get('ok', True):
            return ParseOutcome(CallStatus.ERROR, recipe, recipe.get('error', ''))
        return ParseOutcome(CallStatus.OK, recipe)
