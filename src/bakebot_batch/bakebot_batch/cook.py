"""One recipe through the whole product in one process: parser, AKG, plan inference, checker,
state machine and the headless PyBullet kitchen (no DDS).

:class:`Kitchen` is what a batch worker holds: the spaCy parser, the reasoner, the plan model and
a World with its Primitives, loaded once. The executive's ports are implemented here over those
objects, so the executive's own pipeline (``RecipeRunner``) cooks the recipe exactly as the node
does; a person is simulated by answering every help request ``done`` at once. The world is reset
between recipes.
"""
from __future__ import annotations

import copy
import json
import threading
import time
from collections import Counter
from typing import Any, Sequence

#: Step outcome classes of the report.
ROBOT, PERSON, UNSUPPORTED, NOT_DONE = 'robot', 'person', 'unsupported', 'not_done'


class _Parser:
    """ParserPort over an in-process RecipeParser."""

    def __init__(self, parser: Any) -> None:
        self.parser = parser
        self.ingredients: Sequence[str] = ()

    def available(self) -> bool:
        return True

    def parse(self, text: str, recipe_id: str = '', ingredients: Sequence[str] = ()):
        from bakebot_executive.ports import CallStatus, ParseOutcome
        data = self.parser.parse(text, ingredients=list(ingredients or self.ingredients) or None)
        return ParseOutcome(CallStatus.OK, data.to_dict())


class _Reasoner:
    """ReasonerPort over an in-process akg_reasoner.Reasoner."""

    def __init__(self, reasoner: Any) -> None:
        self.reasoner = reasoner

    def available(self) -> bool:
        return True

    def resolve(self, verb: str, obj: str = '', context: str = ''):
        from bakebot_executive.ports import Resolution
        return Resolution.of_reasoner(self.reasoner.resolve(verb, object=obj, context=context), verb)


def _params(parameters) -> dict:
    """MotionPrimitive parameters -> the bridge's params dict (numbers as floats, ingredients as a list)."""
    out: dict = {}
    for p in parameters:
        if p.name in ('ingredient', 'ingredients'):
            out.setdefault('ingredients', []).append(p.value)
        else:
            out[p.name] = float(p.numeric) if p.numeric is not None else p.value
    return out


class _Bridge:
    """BridgePort over an in-process World + Primitives (what pr2_sim_bridge's node serves)."""

    def __init__(self, world: Any, prims: Any) -> None:
        self.world, self.prims = world, prims
        self.sim_s = 0.0

    def available(self) -> bool:
        return True

    def world_state(self):
        from bakebot_executive.ports import CallStatus
        from bakebot_executive.primitives import ObjectView, WorldView
        try:
            st = self.world.state()
        except Exception as exc:  # noqa: BLE001 - reported like the service's ok=false
            return WorldView(status=CallStatus.ERROR, error=f'{type(exc).__name__}: {exc}')
        oven = st['oven']
        return WorldView(sim_time_s=float(st['sim_time_s']), base_location=st['base_location'],
                         objects={o['name']: ObjectView(o['name'], o['kind'], tuple(o['contents']),
                                                        int(o['particle_count']), o['holder'] or '')
                                  for o in st['objects']},
                         oven_temperature_c=float(oven['temperature_c']), oven_setpoint_c=float(oven['setpoint_c']),
                         oven_door_angle_rad=float(oven['door_angle_rad']), oven_contents=tuple(oven['contents']))

    def run_primitive(self, goal, cancel: threading.Event | None = None, on_feedback=None):
        from bakebot_executive.ports import PrimitiveResult, PrimitiveStatus, outcome_status
        t0 = time.monotonic()
        res = self.prims.run(goal.primitive, goal.target, goal.destination, _params(goal.parameters),
                             feedback=on_feedback, canceled=(cancel.is_set if cancel is not None else None))
        self.sim_s += res.sim_duration_s
        status = outcome_status(res.outcome)
        reason = '' if status is PrimitiveStatus.SUCCEEDED else (res.failure_reason or f'bridge reported {res.outcome}')
        return PrimitiveResult(status, reason, res.detail, float(res.sim_duration_s), int(res.motion_steps_done),
                               time.monotonic() - t0)


class _Person:
    """HelpPort: a person who does every step asked of them, at once."""

    def ask(self, recipe_id, step_index, sentence, verb, instruction, reason, cancel=None):
        from bakebot_executive.help import HelpAnswer
        return HelpAnswer('done', 'batch run: a person did it')


class _Recording:
    """InferencerPort wrapper keeping the plan and its invariant violations (the runner repairs in place)."""

    def __init__(self, inferencer: Any) -> None:
        self.inner = inferencer
        self.violations: list = []

    def infer(self, parsed, core_of=None):
        from bakebot_executive import checker
        plan = self.inner.infer(parsed, core_of=core_of)
        mirror = copy.deepcopy(plan)   # the runner checks and repairs the returned plan the same way
        self.violations = checker.repair(mirror, checker.check(mirror, listed=bool(parsed.get('ingredients'))))
        return plan


def step_class(step: Any, result: Any) -> str:
    """robot: the robot did it; unsupported: planned for a person (the robot cannot); person: a robot
    step a person had to take over; not_done: skipped, failed or never started."""
    if result.outcome == 'succeeded' and result.by_robot:
        return ROBOT
    if result.outcome != 'human_done':
        return NOT_DONE
    return UNSUPPORTED if step is not None and step.kind != 'robot' else PERSON


class Kitchen:
    """Parser, reasoner, plan inference and a headless kitchen, loaded once; cooks one recipe at a time."""

    def __init__(self, weights: str | None = None, plan_only: bool = False) -> None:
        """plan_only: no simulator; steps are classed by the plan alone (robot = planned for the robot)."""
        from akg_reasoner import Reasoner
        from akg_reasoner.config import load_config
        from bakebot_executive.executor import ExecConfig, PlanExecutor
        from bakebot_executive.inference import PlanInferencer
        from bakebot_executive.machine import AssemblyConfig
        from bakebot_executive.pipeline import RecipeRunner
        from pr2_sim_bridge.motion import Motion
        from pr2_sim_bridge.primitives import Primitives
        from pr2_sim_bridge.world import World, load_kitchen_config
        from recipe_parser import RecipeParser

        self.plan_only = plan_only
        self.world = None if plan_only else World(load_kitchen_config(None))
        self.motion = None if plan_only else Motion(self.world)
        self.prims = None if plan_only else Primitives(self.world, self.motion)
        self.bridge = _Bridge(self.world, self.prims)
        self.parser = _Parser(RecipeParser())
        self.inferencer = _Recording(PlanInferencer.load_default(weights))
        executor = PlanExecutor(self.bridge, _Person(), ExecConfig(unavailable_wait_s=0.0))
        self.runner = RecipeRunner(self.parser, _Reasoner(Reasoner.from_default_graph(**load_config())),
                                   lambda: self.inferencer, executor, AssemblyConfig())

    def reset(self) -> None:
        """A fresh kitchen, as /pr2/reset does."""
        self.runner.executor.unsupported.clear()
        if self.world is None:
            return
        self.world.reset()
        self.motion.reset_planner()
        self.prims.perception_errors.clear()
        for v in self.prims.metrics.values():
            v.clear()

    def cook(self, recipe_id: str, text: str, ingredients: Sequence[str] = (),
             cancel: threading.Event | None = None) -> dict:
        """Cook one recipe; the record of the batch report (never raises for a bad recipe)."""
        from bakebot_executive.pipeline import RecipeJob
        self.reset()
        self.bridge.sim_s = 0.0
        self.inferencer.violations = []
        self.parser.ingredients = tuple(ingredients)
        plans: list = []
        job = RecipeJob(str(recipe_id), text)
        if cancel is not None:
            job.cancel = cancel
        t0 = time.monotonic()
        if self.plan_only:
            report = self._plan(job, plans)
        else:
            report = self.runner.run(job, on_plan=plans.append)
        wall = time.monotonic() - t0
        assembled = plans[0] if plans else None
        step_of = {s.index: s for s in assembled.steps} if assembled else {}
        steps = []
        for r in sorted(report.steps, key=lambda r: r.step_index):
            st = step_of.get(r.step_index)
            steps.append({'index': r.step_index, 'sentence_index': r.sentence_index,
                          'primitive': st.primitive if st else r.primitive, 'verb': st.verb if st else '',
                          'outcome': r.outcome, 'by': step_class(st, r), 'attempts': r.attempts,
                          'reason': st.reason if st else '', 'detail': r.detail[:300]})
        sentences: dict[int, list[str]] = {}
        for s in steps:
            if s['sentence_index'] >= 0:
                sentences.setdefault(s['sentence_index'], []).append(s['by'])
        marker = 'deviations from the recipe: '
        deviations = report.message.split(marker, 1)[1].split('; ') if marker in report.message else []
        return {
            'id': str(recipe_id), 'ok': True, 'outcome': report.outcome, 'message': report.message,
            'plan': assembled.summary() if assembled else [],
            'steps': steps,
            'step_counts': dict(Counter(s['by'] for s in steps)),
            'sentences': len(sentences),
            'sentences_by_robot': sum(all(b == ROBOT for b in v) for v in sentences.values()),
            'violations': [v.to_dict() for v in self.inferencer.violations],
            'deviations': deviations,
            'sim_s': round(self.bridge.sim_s, 3), 'wall_s': round(wall, 3),
        }

    def _plan(self, job: Any, plans: list) -> Any:
        """The plan only: each step as if done by whom the plan gives it to."""
        from bakebot_executive.executor import RunReport, StepResult
        prep = self.runner.prepare(job, live=False)
        if prep.assembled is None or prep.report is not None:
            return prep.report
        plans.append(prep.assembled)
        steps = [StepResult(s.index, s.sentence_index, s.sentence, s.primitive, s.parameters,
                            'succeeded' if s.kind == 'robot' else 'human_done', 'planned', 0, s.kind == 'robot')
                 for s in prep.assembled.steps]
        return RunReport('planned', f'{len(steps)} steps planned', steps)

    def close(self) -> None:
        """Disconnect PyBullet."""
        if self.world is not None:
            self.world.close()


def _read(raw: str, line: int) -> tuple[str, str, list]:
    """(id, text, ingredients) of one JSON line; ValueError when it is not a recipe."""
    obj = json.loads(raw)
    if not isinstance(obj, dict) or not isinstance(obj.get('text'), str):
        raise ValueError('not a JSON object with a "text"')
    ingredients = obj.get('ingredients') or []
    if not isinstance(ingredients, list):
        raise ValueError('"ingredients" is not a list')
    return str(obj.get('id', line)), obj['text'], [str(x) for x in ingredients]


class CookJob:
    """bakebot_batch job: one Kitchen per worker; each recipe cooked from a fresh kitchen.

    A recipe still running at timeout_s is canceled and raises TimeoutError, so the engine restarts
    the worker and retries it once (then reports it failed).
    """

    def __init__(self, options: dict) -> None:
        self.kitchen = Kitchen(options.get('weights') or None, bool(options.get('plan_only')))

    def run(self, records: list, timeout_s: float = 0.0) -> list:
        out = []
        for r in records:
            try:
                rid, text, ingredients = _read(r['raw'], r['line'])
            except ValueError as exc:
                out.append({'id': str(r['line']), 'ok': False, 'error': f"line {r['line']}: {exc}"})
                continue
            cancel = threading.Event()
            timer = threading.Timer(timeout_s, cancel.set) if timeout_s > 0 else None
            if timer is not None:
                timer.daemon = True
                timer.start()
            try:
                res = self.kitchen.cook(rid, text, ingredients, cancel)
            finally:
                if timer is not None:
                    timer.cancel()
            if cancel.is_set():
                raise TimeoutError(f'recipe {rid} still running after {timeout_s:g} s (canceled)')
            out.append(res)
        return out
