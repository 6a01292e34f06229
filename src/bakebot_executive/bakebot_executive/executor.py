"""Execution (BakeBot 4.4): run an assembled plan through its state machine against the bridge.

For each robot step: read /pr2/world_state, plan the motion primitives from it, send them to
/pr2/run_primitive; on failure read the state again and replan (next grasp orientation, a tighter
mixing circle, a restock after a simulator restart) up to ``max_attempts``, then ask a person.
A missing bridge pauses the recipe (status ``paused`` with the reason) for up to
``unavailable_wait_s`` and resumes when the bridge is back. No rclpy here: the bridge and the help
desk are injected facades, ``report`` receives every state change.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
import threading
import time
from typing import Any, Callable

from . import checker
from .clients import PrimitiveStatus
from .help import HelpDesk
from .machine import ROBOT, AssembledPlan, AssemblyConfig, Step, apply_effects, assemble, build_machine, \
    symbolic_check
from .primitives import Defaults, MotionPrimitive, Param, PlanContext, describe_facts, plan_motions, \
    retry_context

# ExecutionStatus.state values (msg constants), plus 'paused' (appended to ExecutionStatus.msg).
IDLE, PARSING, PLANNING, RUNNING = 'idle', 'parsing', 'planning', 'running'
WAITING_FOR_HELP, DONE, FAILED, CANCELED, ERROR, PAUSED = \
    'waiting_for_help', 'done', 'failed', 'canceled', 'error', 'paused'
#: The recipe ran to the end, but not as written: a sentence was not executed or an ingredient
#: never reached the dish (ExecutionStatus.DONE_WITH_DEVIATIONS; `done` is a full match).
DONE_WITH_DEVIATIONS = 'done_with_deviations'
# StepOutcome.outcome values.
SUCCEEDED, HUMAN_DONE, SKIPPED, STEP_FAILED, ABORTED, STEP_CANCELED = \
    'succeeded', 'human_done', 'skipped', 'failed', 'aborted', 'canceled'


@dataclass(frozen=True)
class ExecConfig:
    """Execution policy (all from the node's parameters)."""

    max_attempts: int = 3                 # bridge tries per baking primitive before asking a person
    precondition_policy: str = 'help'     # unmet STRIPS precondition: help | run | fail
    unavailable_wait_s: float = 60.0      # pause this long for a missing bridge, then fail the recipe
    availability_poll_s: float = 0.5
    defaults: Defaults = field(default_factory=Defaults)

    def __post_init__(self) -> None:
        """Validate."""
        if self.max_attempts < 1:
            raise ValueError('max_attempts must be >= 1')
        if self.precondition_policy not in ('help', 'run', 'fail'):
            raise ValueError("precondition_policy must be help, run or fail")


@dataclass(frozen=True)
class StatusEvent:
    """One state change, for /bakebot/status and the action feedback."""

    state: str
    step_index: int = 0
    step_total: int = 0
    sentence: str = ''
    primitive: str = ''
    parameters: tuple[Param, ...] = ()
    message: str = ''
    level: str = 'step'        # step (action feedback + status) | motion, recipe (status only)


@dataclass(frozen=True)
class StepResult:
    """How one step ended (mirrors StepOutcome)."""

    step_index: int
    sentence_index: int
    sentence: str
    primitive: str
    parameters: tuple[Param, ...]
    outcome: str
    detail: str = ''
    attempts: int = 0
    by_robot: bool = False


@dataclass
class RunReport:
    """How a recipe run ended."""

    outcome: str                   # done | failed | aborted | canceled
    message: str
    steps: list[StepResult]
    machine_state: str = ''
    elapsed_s: float = 0.0

    @property
    def success(self) -> bool:
        """True when the recipe ran to the end (done, or done with deviations from the recipe)."""
        return self.outcome in ('done', DONE_WITH_DEVIATIONS)

    def sentences_without_human(self) -> tuple[int, int]:
        """(sentences whose every step the robot did, sentences with steps)."""
        by_sentence: dict[int, bool] = {}
        for s in self.steps:
            if s.sentence_index < 0:
                continue
            ok = s.by_robot and s.outcome == SUCCEEDED
            by_sentence[s.sentence_index] = by_sentence.get(s.sentence_index, True) and ok
        return sum(by_sentence.values()), len(by_sentence)


class _Listener:
    """Forwards machine transitions to the report callback (debug trail)."""

    def __init__(self) -> None:
        self.trail: list[str] = []

    def on_enter_state(self, state: Any, event: Any) -> None:
        self.trail.append(f'{event}->{state.id}')


class PlanExecutor:
    """Runs AssembledPlans one at a time."""

    def __init__(self, bridge: Any, help_desk: HelpDesk, config: ExecConfig | None = None,
                 report: Callable[[StatusEvent], None] | None = None,
                 log: Callable[[str, str], None] | None = None) -> None:
        """bridge: BridgeClient-like facade; report: status sink; log(level, text)."""
        self.bridge = bridge
        self.help = help_desk
        self.cfg = config or ExecConfig()
        self._report = report or (lambda _e: None)
        self._log = log or (lambda _lvl, _msg: None)
        self.unsupported: set[str] = set()
        self.last_trail: list[str] = []

    # -- plumbing -------------------------------------------------------------------------
    def _emit(self, plan: AssembledPlan, step: Step | None, state: str, message: str = '',
              primitive: str | None = None, parameters: tuple[Param, ...] | None = None,
              level: str = 'step') -> None:
        ev = StatusEvent(state, step.index if step else 0, len(plan.steps), step.sentence if step else '',
                         primitive if primitive is not None else (step.primitive if step else ''),
                         parameters if parameters is not None else (step.parameters if step else ()),
                         message, level)
        try:
            self._report(ev)
        except Exception as exc:  # noqa: BLE001 - a status problem must not stop the robot
            self._log('warn', f'status not published: {exc}')

    # -- public ---------------------------------------------------------------------------
    def run(self, plan: AssembledPlan, cancel: threading.Event | None = None) -> RunReport:
        """Execute plan step by step; returns the per-step outcomes."""
        cancel = cancel or threading.Event()
        t0 = time.monotonic()
        listener = _Listener()
        machine = build_machine(plan, [listener])
        facts = plan.initial_facts
        results: list[StepResult] = []
        outcome, message = 'done', f'{len(plan.steps)} steps done'
        machine.send('start')
        for step in plan.steps:
            if cancel.is_set():
                outcome, message = 'canceled', f'canceled before step {step.index}'
                break
            res = self._run_step(plan, step, machine, facts, cancel)
            results.append(res)
            if res.outcome in (SUCCEEDED, HUMAN_DONE):
                facts = apply_effects(step, facts)
            if res.outcome == STEP_CANCELED:
                outcome, message = 'canceled', f'canceled during step {step.index}: {res.detail}'
                break
            if res.outcome == ABORTED:
                outcome, message = 'aborted', f'aborted at step {step.index}: {res.detail}'
                break
            if res.outcome == STEP_FAILED:
                outcome, message = 'failed', f'step {step.index} ({step.baking.describe()}) failed: {res.detail}'
                break
            machine.send('advance')
        final_event = {'done': None, 'canceled': 'cancel', 'aborted': 'abort', 'failed': 'fail'}[outcome]
        if final_event is not None:
            machine.send(final_event)
        done_ix = {r.step_index for r in results}
        left = STEP_CANCELED if outcome == 'canceled' else ABORTED
        for step in plan.steps:
            if step.index not in done_ix:
                results.append(StepResult(step.index, step.sentence_index, step.sentence, step.primitive,
                                          step.parameters, left, 'not started', 0, False))
        if outcome == 'done':
            skipped = sum(r.outcome == SKIPPED for r in results)
            human = sum(r.outcome == HUMAN_DONE for r in results)
            message = f'{len(results)} steps: {len(results) - skipped - human} by the robot, ' \
                      f'{human} by a person, {skipped} skipped'
        self.last_trail = listener.trail
        final_state = {'done': DONE, 'canceled': CANCELED, 'aborted': FAILED, 'failed': FAILED}[outcome]
        self._emit(plan, None, final_state, message, primitive='', parameters=(), level='recipe')
        return RunReport(outcome, message, results, str(machine.current_state_value), time.monotonic() - t0)

    # -- one step -------------------------------------------------------------------------
    def _run_step(self, plan: AssembledPlan, step: Step, machine: Any, facts: frozenset,
                  cancel: threading.Event) -> StepResult:
        if step.kind != ROBOT:
            return self._ask(plan, step, step.reason, cancel, attempts=0)
        missing = symbolic_check(step, facts)
        if missing:
            why = f'precondition not met: {describe_facts(missing)}'
            self._log('warn', f'step {step.index} {step.baking.describe()}: {why}')
            if self.cfg.precondition_policy == 'fail':
                return self._result(step, STEP_FAILED, why, 0, False)
            if self.cfg.precondition_policy == 'help':
                machine.send('ask_human')
                return self._ask(plan, step, why, cancel, attempts=0)
        if step.primitive in self.unsupported:
            machine.send('ask_human')
            return self._ask(plan, step, f"the bridge does not support '{step.primitive}'", cancel, 0)
        self._emit(plan, step, RUNNING, f'{step.baking.describe()}')
        outcome, detail, attempts = self._robot(plan, step, facts, cancel)
        if outcome in (SUCCEEDED, STEP_CANCELED, STEP_FAILED):
            return self._result(step, outcome, detail, attempts, outcome == SUCCEEDED)
        machine.send('ask_human')  # outcome == 'human': tries exhausted or unsupported
        return self._ask(plan, step, detail, cancel, attempts)

    def _robot(self, plan: AssembledPlan, step: Step, facts: frozenset,
               cancel: threading.Event) -> tuple[str, str, int]:
        """Plan and run the motion primitives; ('succeeded'|'human'|'failed'|'canceled', detail, tries)."""
        unused = tuple(f[1] for f in sorted(facts) if f[0] == 'unused')
        ctx = PlanContext(0, (), unused, dict(plan.consistencies), self.cfg.defaults)
        attempts = 0
        history: list[str] = []
        while attempts < self.cfg.max_attempts:
            if cancel.is_set():
                return STEP_CANCELED, 'canceled', attempts
            world = self.bridge.world_state()
            if not world.ok:
                if world.error.startswith('unavailable'):
                    history.append(world.error)
                    if not self._wait_for_bridge(plan, step, world.error, cancel):
                        return self._gave_up(cancel, history, attempts)
                    continue
                attempts += 1
                history.append(f'world state error: {world.error}')
                ctx = retry_context(ctx, None)
                continue
            mplan = plan_motions(step.baking, world, ctx)
            if not mplan.found:
                attempts += 1
                history.append(mplan.note)
                ctx = retry_context(ctx, None)
                continue
            if not mplan.motions:
                return SUCCEEDED, mplan.note, attempts
            self._log('info', f'step {step.index} attempt {attempts + 1}: {mplan.note}')
            failed: MotionPrimitive | None = None
            lost = False
            for motion in mplan.motions:
                self._emit(plan, step, RUNNING, f'attempt {attempts + 1}: {motion.describe()}',
                           primitive=motion.primitive, parameters=motion.parameters, level='motion')
                def on_feedback(i: int, n: int, name: str, detail: str, _m: MotionPrimitive = motion,
                                _a: int = attempts) -> None:
                    self._emit(plan, step, RUNNING, f'attempt {_a + 1}: {_m.describe()} motion {i + 1}/{n}: {name}'
                               + (f' ({detail})' if detail else ''), primitive=_m.primitive,
                               parameters=_m.parameters, level='motion')
                res = self.bridge.run_primitive(motion, cancel, on_feedback)
                if res.ok:
                    continue
                if res.status is PrimitiveStatus.CANCELED and cancel.is_set():
                    return STEP_CANCELED, res.reason, attempts + 1
                if res.status is PrimitiveStatus.CANCELED:  # not asked for: e.g. the bridge shutting down
                    res = replace(res, status=PrimitiveStatus.FAILED,
                                  reason=f'the bridge canceled the goal itself ({res.reason})')
                if res.status is PrimitiveStatus.UNSUPPORTED:
                    self.unsupported.add(motion.primitive)
                    return 'human', res.reason, attempts + 1
                history.append(f'{motion.describe()}: {res.status.value}: {res.reason}')
                self._log('warn', f'step {step.index}: {motion.describe()} {res.status.value}: {res.reason}')
                if res.status is PrimitiveStatus.UNAVAILABLE:
                    # not state 'error': listeners (the recorder) take 'error' as the end of a recipe
                    if not self._wait_for_bridge(plan, step, f'step failure: {res.reason}', cancel):
                        return self._gave_up(cancel, history, attempts + 1)
                    lost = True
                else:
                    failed = motion
                break
            else:
                return SUCCEEDED, mplan.note + (f' (after: {"; ".join(history)})' if history else ''), attempts + 1
            if lost:
                continue  # the bridge is back: re-read the state and replan, no try used up
            attempts += 1
            ctx = retry_context(ctx, failed)
        return 'human', f'{attempts} tries failed: ' + '; '.join(dict.fromkeys(history[-3:])), attempts

    def _gave_up(self, cancel: threading.Event, history: list[str], attempts: int) -> tuple[str, str, int]:
        if cancel.is_set():
            return STEP_CANCELED, 'canceled while the bridge was unavailable', attempts
        return STEP_FAILED, f'bridge unavailable for {self.cfg.unavailable_wait_s:g} s: {history[-1]}', attempts

    def _wait_for_bridge(self, plan: AssembledPlan, step: Step, reason: str, cancel: threading.Event) -> bool:
        """Pause until the bridge is back (True) or unavailable_wait_s passed / canceled (False)."""
        self._emit(plan, step, PAUSED, f'paused: {reason}; waiting up to {self.cfg.unavailable_wait_s:g} s '
                                       f'for the bridge')
        self._log('error', f'bridge unavailable at step {step.index}: {reason}')
        deadline = time.monotonic() + self.cfg.unavailable_wait_s
        while time.monotonic() < deadline:
            if cancel.wait(self.cfg.availability_poll_s):
                return False
            if self.bridge.available():
                self._emit(plan, step, RUNNING, 'resumed: the bridge is back; re-reading the world state')
                self._log('info', f'bridge back: resuming step {step.index}')
                return True
        return False

    def _ask(self, plan: AssembledPlan, step: Step, reason: str, cancel: threading.Event,
             attempts: int) -> StepResult:
        self._emit(plan, step, WAITING_FOR_HELP, f'asking a person: {reason}', primitive='human')
        self._log('warn', f'step {step.index}: asking a person ({reason})')
        ans = self.help.ask(plan.recipe_id, step.index, step.sentence, step.verb, step.instruction or step.sentence,
                            reason, cancel)
        detail = f'{reason}; person answered {ans.answer}' + (f' ({ans.note})' if ans.note else '')
        outcome = {'done': HUMAN_DONE, 'skip': SKIPPED, 'abort': ABORTED, 'canceled': STEP_CANCELED}[ans.answer]
        return self._result(step, outcome, detail, attempts, False)

    @staticmethod
    def _result(step: Step, outcome: str, detail: str, attempts: int, by_robot: bool) -> StepResult:
        return StepResult(step.index, step.sentence_index, step.sentence, step.primitive, step.parameters,
                          outcome, detail, attempts, by_robot)


# --------------------------------------------------------------------------------------------
# The whole pipeline for one recipe: parse -> resolve verbs -> infer plan -> assemble -> execute.
# --------------------------------------------------------------------------------------------

@dataclass
class RecipeJob:
    """One recipe to cook: text (action goals) or an already parsed recipe (/recipe/parsed)."""

    recipe_id: str
    text: str = ''
    parsed: dict | None = None
    source: str = 'action'
    cancel: threading.Event = field(default_factory=threading.Event)


class RecipeRunner:
    """Runs RecipeJobs through parser, reasoner, plan inference, assembly and the PlanExecutor."""

    def __init__(self, parser: Any, reasoner: Any, inferencer: Callable[[], Any], executor: PlanExecutor,
                 assembly: Any = None, report: Callable[[StatusEvent], None] | None = None,
                 log: Callable[[str, str], None] | None = None) -> None:
        """inferencer: a zero-argument callable returning an object with infer(parsed, core_of=...)."""
        self.parser = parser
        self.reasoner = reasoner
        self._inferencer_factory = inferencer
        self._inferencer: Any = None
        self._inferencer_error = ''
        self.executor = executor
        self.assembly = assembly or AssemblyConfig()
        self._report = report or (lambda _e: None)
        self._log = log or (lambda _lvl, _msg: None)
        self.last_plan: Any = None

    def inferencer(self) -> Any:
        """The plan inferencer, loaded on first use (None with inferencer_error set if it cannot load)."""
        if self._inferencer is None:  # retried per recipe: the weights may be trained later
            try:
                self._inferencer = self._inferencer_factory()
                self._inferencer_error = ''
            except Exception as exc:  # noqa: BLE001 - reported per recipe
                self._inferencer_error = f'plan inference unavailable: {type(exc).__name__}: {exc}'
        return self._inferencer

    @property
    def inferencer_error(self) -> str:
        """Why the inferencer did not load ('' when it did or was not tried)."""
        return self._inferencer_error

    def _emit(self, state: str, message: str) -> None:
        try:
            self._report(StatusEvent(state, message=message, level='recipe'))
        except Exception as exc:  # noqa: BLE001
            self._log('warn', f'status not published: {exc}')

    def _wait_for(self, what: str, available: Callable[[], bool], reason: str, cancel: threading.Event) -> bool:
        cfg = self.executor.cfg
        self._emit(PAUSED, f'paused: {reason}; waiting up to {cfg.unavailable_wait_s:g} s for {what}')
        self._log('error', f'{what} unavailable: {reason}')
        deadline = time.monotonic() + cfg.unavailable_wait_s
        while time.monotonic() < deadline:
            if cancel.wait(cfg.availability_poll_s):
                return False
            if available():
                self._emit(PLANNING, f'resumed: {what} is back')
                return True
        return False

    def _end(self, outcome: str, message: str, state: str, t0: float) -> RunReport:
        self._emit(state, message)
        return RunReport(outcome, message, [], 'idle', time.monotonic() - t0)

    def run(self, job: RecipeJob) -> RunReport:
        """Cook one recipe; never raises."""
        t0 = time.monotonic()
        try:
            return self._run(job, t0)
        except Exception as exc:  # noqa: BLE001 - bad input must never crash the node
            self._log('error', f'recipe {job.recipe_id} crashed: {type(exc).__name__}: {exc}')
            return self._end('failed', f'internal error: {type(exc).__name__}: {exc}', ERROR, t0)

    def _run(self, job: RecipeJob, t0: float) -> RunReport:
        parsed = job.parsed
        if parsed is None:
            if not job.text.strip():
                return self._end('refused', 'empty recipe text', ERROR, t0)
            self._emit(PARSING, f'parsing {len(job.text)} characters')
            while True:
                out = self.parser.parse(job.text, job.recipe_id)
                if out.status.value == 'ok':
                    parsed = dict(out.recipe)
                    break
                if out.status.value == 'error':
                    return self._end('refused', f'parse error: {out.error}', ERROR, t0)
                if not self._wait_for('the parser', self.parser.available, out.error, job.cancel):
                    if job.cancel.is_set():
                        return self._end('canceled', 'canceled while waiting for the parser', CANCELED, t0)
                    return self._end('failed', f'parser unavailable: {out.error}', FAILED, t0)
        if not parsed.get('ok', True):
            return self._end('refused', f"parse error: {parsed.get('error') or 'parser refused the text'}", ERROR, t0)
        if job.cancel.is_set():
            return self._end('canceled', 'canceled before planning', CANCELED, t0)
        self._emit(PLANNING, f"resolving {len(parsed.get('verbs', []) or [])} verbs")
        resolutions = self._resolve_all(parsed, job)
        if isinstance(resolutions, RunReport):
            return resolutions
        inf = self.inferencer()
        if inf is None:
            return self._end('failed', self._inferencer_error, ERROR, t0)
        plan_obj = inf.infer(parsed, core_of=self._core_lookup(parsed, resolutions))
        violations = self._check(plan_obj, parsed)
        plan = plan_obj.to_dict() if hasattr(plan_obj, 'to_dict') else dict(plan_obj)
        cfg = replace(self.assembly, unsupported=frozenset(self.assembly.unsupported) | self.executor.unsupported)
        assembled = assemble(plan, parsed, resolutions, cfg, recipe_id=job.recipe_id)
        self.last_plan = assembled
        if not any(st.sentence_index >= 0 for st in assembled.steps):
            return self._end('refused', 'no instructions to execute: the plan has no actions', ERROR, t0)
        self._log('info', f'recipe {job.recipe_id}: {len(assembled.steps)} steps:\n  ' +
                  '\n  '.join(assembled.summary()))
        if job.cancel.is_set():
            return self._end('canceled', 'canceled before execution', CANCELED, t0)
        report = self.executor.run(assembled, job.cancel)
        return self._deviations(report, plan, violations, assembled)

    def _check(self, plan_obj: Any, parsed: dict) -> list:
        """Run the plan invariants; repair what a person can do; say what is wrong on the status."""
        if not hasattr(plan_obj, 'sentences'):
            return []
        found = checker.check(plan_obj, listed=bool(parsed.get('ingredients')))
        violations = checker.repair(plan_obj, found)
        if violations:
            self._emit(PLANNING, checker.format_violations(violations))
            self._log('warn', checker.format_violations(violations))
        return violations

    def _deviations(self, report: RunReport, plan: dict, violations: list,
                    assembled: AssembledPlan) -> RunReport:
        """`done` only when every sentence was executed and every ingredient reached the dish."""
        if report.outcome != 'done':
            return report
        done_ok = (SUCCEEDED, HUMAN_DONE)
        not_executed = sorted({r.sentence_index + 1 for r in report.steps
                               if r.sentence_index >= 0 and r.outcome not in done_ok})
        reached = set()
        args_of = {st.index: st.args for st in assembled.steps}
        for r in report.steps:
            if r.outcome in done_ok and r.sentence_index >= 0:   # mise en place reaches no dish
                args = args_of.get(r.step_index) or {}
                reached.update(str(args[k]) for k in ('ingredient', 'object') if args.get(k))
        by_sentence = {int(s.get('index', i)): s for i, s in enumerate(plan.get('sentences') or [])}
        for r in report.steps:
            if r.outcome in done_ok and r.primitive == 'human' and r.sentence_index in by_sentence:
                reached.update(by_sentence[r.sentence_index].get('ingredients') or [])
        used_by_plan = {str(a.get('args', {}).get('ingredient') or a.get('args', {}).get('object'))
                        for s in plan.get('sentences') or [] for a in s.get('actions') or []}
        missing = [x for x in plan.get('ingredients') or [] if x not in reached and
                   (x in used_by_plan or any(v.kind == 'unused_ingredient' and f"'{x}'" in v.message
                                             for v in violations))]
        flagged = [v for v in violations if not v.repaired and v.kind != 'unused_ingredient']
        if not (not_executed or missing or flagged):
            return report
        parts = []
        if not_executed:
            parts.append('sentences not executed: ' + ', '.join(map(str, not_executed)))
        if missing:
            parts.append('ingredients that never reached the dish: ' + ', '.join(missing))
        parts += [v.message for v in flagged]
        message = f'{report.message}; deviations from the recipe: ' + '; '.join(parts)
        self._emit(DONE_WITH_DEVIATIONS, message)
        return replace(report, outcome=DONE_WITH_DEVIATIONS, message=message)

    @staticmethod
    def _core_lookup(parsed: dict, resolutions: dict) -> Callable[..., Any]:
        """Sense lookup for the inferencer: the reasoner's resolution of a verb, resolved before
        inference starts (verb dict, verb index or lemma; None when unknown).  It never calls a server."""
        by_lemma = {str(v.get('lemma', '')): resolutions.get(int(v.get('index', i)))
                    for i, v in enumerate(parsed.get('verbs', []) or [])}

        def sense_of(verb: Any, *_a: Any, **_k: Any) -> Any:
            """The AKG resolution of a verb, None when unknown."""
            if isinstance(verb, Mapping):
                r = resolutions.get(int(verb.get('index', -1))) or by_lemma.get(str(verb.get('lemma', '')))
            elif isinstance(verb, int):
                r = resolutions.get(verb)
            else:
                r = by_lemma.get(str(verb))
            return r if r is not None and getattr(r, 'matched', True) else None
        return sense_of

    def preview(self, text: str) -> tuple[dict | None, dict | None, str]:
        """The inferred plan of a recipe text without executing it: (plan, parsed, error).

        No status is published and nothing waits for a missing server: an unavailable parser or reasoner is
        an error in the answer (this serves /bakebot/plan_recipe).
        """
        try:
            if not text.strip():
                return None, None, 'empty recipe text'
            out = self.parser.parse(text, 'plan-preview')
            if out.status.value != 'ok':
                return None, None, f'parse error: {out.error}'
            parsed = dict(out.recipe)
            if not parsed.get('ok', True):
                return None, parsed, f"parse error: {parsed.get('error') or 'parser refused the text'}"
            resolutions: dict = {}
            sentences = {int(s.get('index', i)): s.get('text', '')
                         for i, s in enumerate(parsed.get('sentences', []) or [])}
            for i, v in enumerate(parsed.get('verbs', []) or []):
                lemma = str(v.get('lemma') or v.get('surface') or '')
                obj = next((a.get('text', '') for a in v.get('arguments', []) or [] if a.get('role') == 'object'),
                           '')
                r = self.reasoner.resolve(lemma, obj, sentences.get(int(v.get('sentence_index', -1)), ''))
                if r.status.value == 'unavailable':
                    return None, parsed, f'reasoner unavailable: {r.error}'
                resolutions[int(v.get('index', i))] = r
            inf = self.inferencer()
            if inf is None:
                return None, parsed, self._inferencer_error
            plan_obj = inf.infer(parsed, core_of=self._core_lookup(parsed, resolutions))
            return (plan_obj.to_dict() if hasattr(plan_obj, 'to_dict') else dict(plan_obj)), parsed, ''
        except Exception as exc:  # noqa: BLE001 - bad input must never crash the node
            return None, None, f'internal error: {type(exc).__name__}: {exc}'

    def _resolve_all(self, parsed: dict, job: RecipeJob) -> dict | RunReport:
        t0 = time.monotonic()
        out: dict = {}
        cache: dict = {}
        sentences = {int(s.get('index', i)): s.get('text', '') for i, s in enumerate(parsed.get('sentences', []) or [])}
        for i, v in enumerate(parsed.get('verbs', []) or []):
            lemma = str(v.get('lemma') or v.get('surface') or '')
            obj = next((a.get('text', '') for a in v.get('arguments', []) or [] if a.get('role') == 'object'), '')
            key = (lemma, obj)
            while key not in cache:
                r = self.reasoner.resolve(lemma, obj, sentences.get(int(v.get('sentence_index', -1)), ''))
                if r.status.value != 'unavailable':
                    cache[key] = r
                    break
                if not self._wait_for('the reasoner', self.reasoner.available, r.error, job.cancel):
                    if job.cancel.is_set():
                        return self._end('canceled', 'canceled while waiting for the reasoner', CANCELED, t0)
                    return self._end('failed', f'reasoner unavailable: {r.error}', FAILED, t0)
            out[int(v.get('index', i))] = cache[key]
        return out

