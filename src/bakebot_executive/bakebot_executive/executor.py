"""Execution (BakeBot 4.4): run an assembled plan through its state machine against the bridge.

For each robot step: check its kitchen precondition (kitchen.py), read /pr2/world_state, plan the
motion primitives from it, send them to /pr2/run_primitive; on failure read the state again and
replan (next grasp orientation, a tighter mixing circle) up to ``max_attempts``, then ask a person.
A missing bridge pauses the recipe (status ``paused`` with the reason) for up to
``unavailable_wait_s``. After any resume (the bridge back, or a restarted executive going on with a
journaled recipe) the executive first waits until the bridge is idle (a goal of the previous
executive may still run), then compares the world with the kitchen the plan expects (continuity.py):
a step the bridge finished meanwhile counts as done, a difference is repaired by re-doing the done
steps from fresh stock, else a person is asked. At the end the dish in the world is compared with
the plan's goal (verify.py): ``done`` only when they match. No rclpy here: the bridge and the help desk are ports, ``report`` receives every state change.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
import threading
import time
from typing import Any, Callable

from . import kitchen as K
from .continuity import describe, world_difference
from .machine import MISE_EN_PLACE, ROBOT, AssembledPlan, Step, build_machine, effects, precondition
from .ports import BRIDGE_SILENT, BridgePort, CallStatus, HelpPort, PrimitiveStatus
from .primitives import HUMAN, Defaults, MotionPrimitive, Param, PlanContext, plan_motions, retry_context
from .settings import param
from .verify import step_effect_seen, verify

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
#: Not an outcome: on_step gets it (and the journal keeps it) before a robot step's first bridge goal, so a
#: restarted executive knows the step was in flight and looks for its effect in the world before redoing it.
STARTED = 'started'


@dataclass(frozen=True)
class ExecConfig:
    """Execution policy (all from the node's parameters)."""

    max_attempts: int = param(3, 'bridge tries per baking primitive (replanning in between) before asking a '
                                 'person', (1, 20))
    precondition_policy: str = param('help', 'unmet kitchen precondition of a baking primitive: help | run | fail')
    unavailable_wait_s: float = param(60.0, 's a recipe pauses for a missing bridge/reasoner/parser before failing',
                                      (0.0, 3600.0))
    availability_poll_s: float = param(0.5, 's between availability checks while paused', (0.01, 10.0))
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

    outcome: str                   # done | done_with_deviations | failed | aborted | canceled | refused
    message: str
    steps: list[StepResult]
    machine_state: str = ''
    elapsed_s: float = 0.0
    deviations: tuple[str, ...] = ()   # how the run differs from the recipe (done_with_deviations lists them)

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
        """An empty trail."""
        self.trail: list[str] = []

    def on_enter_state(self, state: Any, event: Any) -> None:
        self.trail.append(f'{event}->{state.id}')


#: _robot's outcome when the bridge came back mid-step: compare the world, then run the step again.
_RESUMED = 'resumed'
_DONE_OK = (SUCCEEDED, HUMAN_DONE)
#: The idle probe: a wait of 0 s, accepted only when no other goal runs (the bridge takes one at a time).
IDLE_PROBE = MotionPrimitive('wait', parameters=(Param.number('duration', 0.0, 's', 'executive'),))


class PlanExecutor:
    """Runs AssembledPlans one at a time."""

    def __init__(self, bridge: BridgePort, help_desk: HelpPort, config: ExecConfig | None = None,
                 report: Callable[[StatusEvent], None] | None = None,
                 log: Callable[[str, str], None] | None = None) -> None:
        """bridge, help_desk: ports; report: status sink; log(level, text)."""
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
    def run(self, plan: AssembledPlan, cancel: threading.Event | None = None,
            done: Mapping[int, StepResult] | None = None,
            on_step: Callable[[StepResult], None] | None = None,
            conclude: Callable[[RunReport], RunReport] | None = None) -> RunReport:
        """Execute plan step by step; returns the per-step outcomes.

        done: steps finished before a restart (from the journal): not run again, and the world is
        compared with the kitchen they lead to before the next step; an entry with outcome STARTED is the
        step that was in flight (its effect is looked for in the world). on_step: called per finished step,
        and with a STARTED result before a robot step's first bridge goal.
        conclude: adds the caller's deviations to a run that reached the end, before its one final status.
        """
        cancel = cancel or threading.Event()
        in_flight = {i for i, r in (done or {}).items() if r.outcome == STARTED}
        done = {i: r for i, r in (done or {}).items() if r.outcome != STARTED}
        on_step = on_step or (lambda _r: None)
        t0 = time.monotonic()
        listener = _Listener()
        machine = build_machine(plan, [listener])
        state = plan.initial_state
        results: list[StepResult] = []
        deviations: list[str] = []
        outcome, message = 'done', f'{len(plan.steps)} steps done'
        check_world = bool(done or in_flight)
        if done or in_flight:
            said = [f'steps {", ".join(map(str, sorted(done)))} were done before'] if done else []
            said += [f'step {", ".join(map(str, sorted(in_flight)))} was in flight'] if in_flight else []
            self._emit(plan, None, RUNNING, f'resumed after a restart: {"; ".join(said)}', level='recipe')
        machine.send('start')
        for step in plan.steps:
            if step.index in done:
                res = done[step.index]
            elif cancel.is_set():
                outcome, message = 'canceled', f'canceled before step {step.index}'
                break
            else:
                res = None
                started = step.index in in_flight
                while res is None:
                    if check_world and step.primitive != MISE_EN_PLACE:
                        check_world = False
                        stop = self._reconcile(plan, step, results, deviations, cancel, started)
                        if stop is not None:
                            res = stop
                            break
                    if step.kind == ROBOT and not started:
                        started = True
                        on_step(self._result(step, STARTED, 'its bridge goals are being sent', 0, True))
                    res = self._run_step(plan, step, machine, state, cancel)
                    check_world = res is None
                on_step(res)
            results.append(res)
            if res.outcome in _DONE_OK:
                state = effects(step, state)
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
            deviations += self._verify_dish(plan, results, cancel)
        self.last_trail = listener.trail
        report = RunReport(outcome, message, results, str(machine.current_state_value), time.monotonic() - t0,
                           tuple(deviations))
        if outcome == 'done' and conclude is not None:
            report = conclude(report)
        if report.outcome == 'done' and report.deviations:
            report = replace(report, outcome=DONE_WITH_DEVIATIONS, message=f'{report.message}; deviations from the '
                             f'recipe: ' + '; '.join(report.deviations))
        final_state = {'done': DONE, DONE_WITH_DEVIATIONS: DONE_WITH_DEVIATIONS, 'canceled': CANCELED,
                       'aborted': FAILED, 'failed': FAILED}[report.outcome]
        self._emit(plan, None, final_state, report.message, primitive='', parameters=(), level='recipe')
        return report

    def _verify_dish(self, plan: AssembledPlan, results: list[StepResult], cancel: threading.Event) -> list[str]:
        """Deviations of the dish in the world from the plan's goal (verify.py)."""
        world = self.bridge.world_state()
        if world.status is CallStatus.UNAVAILABLE and plan.steps and \
                self._wait_for_bridge(plan, plan.steps[-1], f'reading the dish: {world.error}', cancel):
            world = self.bridge.world_state()
        found = verify(plan, [(r.step_index, r.outcome) for r in results], world)
        for d in found:
            self._log('warn', f'end of recipe {plan.recipe_id}: {d}')
        return found

    # -- one step -------------------------------------------------------------------------
    def _run_step(self, plan: AssembledPlan, step: Step, machine: Any, state: K.KitchenState,
                  cancel: threading.Event) -> StepResult | None:
        """The step's result; None when the bridge came back mid-step (compare the world, run it again)."""
        if step.kind != ROBOT:
            return self._ask(plan, step, step.reason, cancel, attempts=0)
        why_not = precondition(step, state)
        if why_not:
            why = f'precondition not met: {why_not}'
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
        outcome, detail, attempts = self._robot(plan, step, state, cancel)
        if outcome == _RESUMED:
            return None
        if outcome in (SUCCEEDED, STEP_CANCELED, STEP_FAILED):
            return self._result(step, outcome, detail, attempts, outcome == SUCCEEDED)
        machine.send('ask_human')  # outcome == 'human': tries exhausted or unsupported
        return self._ask(plan, step, detail, cancel, attempts)

    def _robot(self, plan: AssembledPlan, step: Step, state: K.KitchenState,
               cancel: threading.Event) -> tuple[str, str, int]:
        """Plan and run the motion primitives; (succeeded|human|failed|canceled|resumed, detail, tries)."""
        ctx = PlanContext(0, (), tuple(state.unused), dict(plan.consistencies), self.cfg.defaults)
        attempts = 0
        history: list[str] = []
        while attempts < self.cfg.max_attempts:
            if cancel.is_set():
                return STEP_CANCELED, 'canceled', attempts
            world = self.bridge.world_state()
            if world.status is CallStatus.UNAVAILABLE:
                history.append(f'unavailable: {world.error}')
                if not self._wait_for_bridge(plan, step, history[-1], cancel):
                    return self._gave_up(cancel, history, attempts)
                return _RESUMED, history[-1], attempts
            if not world.ok:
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
            failed_reason = ''
            for motion in mplan.motions:
                res = self._send(plan, step, motion, attempts, cancel)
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
                if res.status is PrimitiveStatus.REJECTED:
                    # the bridge runs one goal at a time: one the executive gave up on (or a previous
                    # executive's) still runs. Resume: wait until it ends, look at the world again; no try lost
                    return _RESUMED, res.reason, attempts
                history.append(f'{motion.describe()}: {res.status.value}: {res.reason}')
                self._log('warn', f'step {step.index}: {motion.describe()} {res.status.value}: {res.reason}')
                if res.status is PrimitiveStatus.UNAVAILABLE:
                    # not state 'error': listeners (the recorder) take 'error' as the end of a recipe
                    if not self._wait_for_bridge(plan, step, f'step failure: {res.reason}', cancel):
                        return self._gave_up(cancel, history, attempts + 1)
                    return _RESUMED, history[-1], attempts   # the loss costs no try
                failed, failed_reason = motion, res.reason
                break
            else:
                return SUCCEEDED, mplan.note + (f' (after: {"; ".join(history)})' if history else ''), attempts + 1
            attempts += 1
            ctx = retry_context(ctx, failed, failed_reason)
        return 'human', f'{attempts} tries failed: ' + '; '.join(dict.fromkeys(history[-3:])), attempts

    def _send(self, plan: AssembledPlan, step: Step, motion: MotionPrimitive, attempts: int,
              cancel: threading.Event) -> Any:
        """One bridge goal, its motion feedback on the status (counts never past their total)."""
        self._emit(plan, step, RUNNING, f'attempt {attempts + 1}: {motion.describe()}',
                   primitive=motion.primitive, parameters=motion.parameters, level='motion')

        def on_feedback(i: int, n: int, name: str, detail: str) -> None:
            if name == BRIDGE_SILENT:
                self._emit(plan, step, PAUSED, f'paused: {detail}; keeping the goal {motion.describe()} while no '
                           f'other bridge takes over', primitive=motion.primitive, parameters=motion.parameters)
                self._log('warn', f'step {step.index}: {detail}; waiting for the bridge')
                return
            n = max(int(n), 1)
            self._emit(plan, step, RUNNING, f'attempt {attempts + 1}: {motion.describe()} motion '
                       f'{min(max(int(i), 0) + 1, n)}/{n}: {name}' + (f' ({detail})' if detail else ''),
                       primitive=motion.primitive, parameters=motion.parameters, level='motion')
        return self.bridge.run_primitive(motion, cancel, on_feedback)

    def _bridge_idle(self, plan: AssembledPlan, step: Step, cancel: threading.Event) -> tuple[bool, bool]:
        """Wait until the bridge takes a goal again (the idle probe succeeds): (idle, an earlier goal ran to
        its end meanwhile); idle is False when unavailable_wait_s passed or the recipe was canceled. A bridge
        without 'wait' counts as idle."""
        deadline = time.monotonic() + self.cfg.unavailable_wait_s
        told = False
        while not cancel.is_set():
            res = self.bridge.run_primitive(IDLE_PROBE, cancel)
            if res.status is PrimitiveStatus.UNAVAILABLE:
                if not self._wait_for_bridge(plan, step, f'unavailable: {res.reason}', cancel):
                    return False, told
                continue
            if res.status is not PrimitiveStatus.REJECTED:
                if told:
                    self._emit(plan, step, RUNNING, 'resumed: the bridge is idle again')
                return res.status is not PrimitiveStatus.CANCELED, told
            if not told:
                told = True
                self._emit(plan, step, PAUSED, 'paused: the bridge still runs an earlier goal; waiting up to '
                                               f'{self.cfg.unavailable_wait_s:g} s for it to end')
            if time.monotonic() >= deadline or cancel.wait(self.cfg.availability_poll_s):
                return False, told
        return False, told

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
                self._emit(plan, step, RUNNING, 'resumed: the bridge is back; comparing the world with the plan')
                self._log('info', f'bridge back: resuming step {step.index}')
                return True
        return False

    # -- after a resume -------------------------------------------------------------------
    def _reconcile(self, plan: AssembledPlan, step: Step, results: list[StepResult], deviations: list[str],
                   cancel: threading.Event, started: bool = True) -> StepResult | None:
        """Make the world the kitchen the done steps lead to, before step runs.

        started: step's goals had been sent (it was in flight: the bridge may have finished it meanwhile,
        look for its effect); False for a step the previous executive never began.
        None when it is (or a person said to go on); else the StepResult that ends the recipe.
        """
        redo = [plan.steps[r.step_index] for r in results if r.outcome in _DONE_OK]
        for _round in range(3):     # the bridge may die again while steps are re-done
            expected = plan.initial_state
            for s in redo:
                expected = effects(s, expected)
            idle, ran_on = self._bridge_idle(plan, step, cancel)
            if not idle:
                return self._result(step, *self._gave_up(cancel, ['the bridge did not become idle'], 0), False)
            world = self.bridge.world_state()
            if world.status is CallStatus.UNAVAILABLE:
                if not self._wait_for_bridge(plan, step, f'unavailable: {world.error}', cancel):
                    return self._result(step, *self._gave_up(cancel, [world.error], 0), False)
                continue
            if step.kind == ROBOT and (started or ran_on) and step_effect_seen(step, expected, world, ran_on):
                self._log('info', f'step {step.index} {step.baking.describe()}: done by the bridge before the '
                                  f'restart (found in the world)')
                return self._result(step, SUCCEEDED, 'done by the bridge before the restart (found in the world)',
                                    1, True)
            diff = world_difference(expected, world) if world.ok else [f'world state error: {world.error}']
            if not diff:
                return None
            text = describe(diff)
            self._log('warn', f'after the resume the world differs from the plan: {text}')
            if not any(s.primitive == MISE_EN_PLACE for s in redo):
                return self._ask_difference(plan, step, text, deviations, cancel)
            self._emit(plan, step, RUNNING, f'resumed: the world differs from the plan ({text}); re-doing steps '
                       + ', '.join(str(s.index) for s in redo) + ' from fresh stock')
            state, again = plan.initial_state, False
            for s in redo:
                if s.kind == ROBOT:
                    outcome, detail, _n = self._robot(plan, s, state, cancel)
                else:
                    ans = self._ask(plan, s, f're-do after the restart: {s.reason}', cancel, 0)
                    outcome, detail = ans.outcome, ans.detail
                if outcome == _RESUMED:
                    again = True
                    break
                if outcome == STEP_CANCELED:
                    return self._result(step, STEP_CANCELED, detail, 0, False)
                if outcome not in _DONE_OK:
                    return self._ask_difference(plan, step, f'{text} (re-doing step {s.index} failed: {detail})',
                                                deviations, cancel)
                state = effects(s, state)
            if not again:
                return None
        return self._ask_difference(plan, step, 'the bridge kept restarting while steps were re-done',
                                    deviations, cancel)

    def _ask_difference(self, plan: AssembledPlan, step: Step, text: str, deviations: list[str],
                        cancel: threading.Event) -> StepResult | None:
        """A person makes the world match (done), leaves it (skip: a deviation) or aborts."""
        res = self._ask(plan, step, f'after the restart the kitchen differs from the plan: {text}; please make it '
                        f'so', cancel, 0)
        if res.outcome == HUMAN_DONE:
            return None
        if res.outcome == SKIPPED:
            deviations.append(f'the kitchen differed from the plan after a restart: {text}')
            return None
        return res

    def _ask(self, plan: AssembledPlan, step: Step, reason: str, cancel: threading.Event,
             attempts: int) -> StepResult:
        self._emit(plan, step, WAITING_FOR_HELP, f'asking a person: {reason}', primitive=HUMAN)
        self._log('warn', f'step {step.index}: asking a person ({reason})')
        ans = self.help.ask(plan.recipe_id, step.index, step.sentence, step.verb, step.instruction or step.sentence,
                            reason, cancel)
        detail = f'{reason}; person answered {ans.answer}' + (f' ({ans.note})' if ans.note else '')
        outcome = {'done': HUMAN_DONE, 'skip': SKIPPED, 'abort': ABORTED, 'canceled': STEP_CANCELED}[ans.answer]
        return replace(self._result(step, outcome, detail, attempts, False), primitive=HUMAN)

    @staticmethod
    def _result(step: Step, outcome: str, detail: str, attempts: int, by_robot: bool) -> StepResult:
        return StepResult(step.index, step.sentence_index, step.sentence, step.primitive, step.parameters,
                          outcome, detail, attempts, by_robot)
