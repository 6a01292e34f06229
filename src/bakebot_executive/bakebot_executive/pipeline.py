"""The recipe pipeline: parse -> resolve every verb's AKG sense -> infer the plan -> check -> assemble
-> execute -> compare with the recipe (one final status, after the comparison).

:meth:`RecipeRunner.prepare` is everything before execution, and both :meth:`RecipeRunner.run`
(the /bakebot/execute_recipe action and /recipe/parsed) and :meth:`RecipeRunner.preview`
(/bakebot/plan_recipe) go through it: a preview is a run minus execution, without statuses and
without waiting for a missing server. The senses are resolved before inference starts, so
inference never calls a server. No rclpy: the parser, the reasoner and the plan inferencer are ports.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
import importlib
import threading
import time
from typing import Any, Callable

from . import checker
from .executor import CANCELED, ERROR, FAILED, HUMAN_DONE, PARSING, PAUSED, PLANNING, SUCCEEDED, PlanExecutor, \
    RunReport, StatusEvent, StepResult
from .machine import AssembledPlan, AssemblyConfig, assemble
from .ports import CallStatus, ParserPort, ReasonerPort, Resolution
from .primitives import HUMAN


@dataclass
class RecipeJob:
    """One recipe to cook: text (action goals) or an already parsed recipe (/recipe/parsed).

    done: steps finished before the executive restarted (journal), with the plan signature they
    belong to; a resumed recipe goes on after them.
    """

    recipe_id: str
    text: str = ''
    parsed: dict | None = None
    source: str = 'action'
    cancel: threading.Event = field(default_factory=threading.Event)
    done: dict[int, StepResult] = field(default_factory=dict)
    signature: tuple[str, ...] = ()


@dataclass
class Prepared:
    """A recipe ready to execute (or the report of why it is not)."""

    parsed: dict | None = None
    plan: dict | None = None               # RecipePlan.to_dict(), after the checker's repairs
    violations: list = field(default_factory=list)
    assembled: AssembledPlan | None = None
    report: RunReport | None = None        # set when the recipe ends before execution


def signature(plan: AssembledPlan) -> tuple[str, ...]:
    """What must not change for a journaled recipe to resume: its steps, in order."""
    return tuple(f'{s.index}:{s.kind}:{s.baking.describe()}' for s in plan.steps)


def load_inferencer(spec: str, weights: str = '') -> Any:
    """'module:callable' (e.g. bakebot_executive.inference:PlanInferencer.load_default), called with the
    weights file when one is given."""
    module, _, attr = spec.partition(':')
    obj: Any = importlib.import_module(module)
    for part in attr.split('.') if attr else []:
        obj = getattr(obj, part)
    return obj(weights) if weights else obj()


class _Silent(Exception):
    """A preview gives up at once where a run would pause and wait."""


class RecipeRunner:
    """Runs RecipeJobs through parser, reasoner, plan inference, assembly and the PlanExecutor."""

    def __init__(self, parser: ParserPort, reasoner: ReasonerPort, inferencer: Callable[[], Any],
                 executor: PlanExecutor, assembly: AssemblyConfig | None = None,
                 report: Callable[[StatusEvent], None] | None = None,
                 log: Callable[[str, str], None] | None = None) -> None:
        """inferencer: a zero-argument callable returning an InferencerPort (loaded on first use)."""
        self.parser = parser
        self.reasoner = reasoner
        self._inferencer_factory = inferencer
        self._inferencer: Any = None
        self._inferencer_error = ''
        self.executor = executor
        self.assembly = assembly or AssemblyConfig()
        self._report = report or (lambda _e: None)
        self._log = log or (lambda _lvl, _msg: None)
        self.last_plan: AssembledPlan | None = None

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

    # -- the two uses -------------------------------------------------------------------------
    def run(self, job: RecipeJob, on_plan: Callable[[AssembledPlan], None] | None = None,
            on_step: Callable[[StepResult], None] | None = None) -> RunReport:
        """Cook one recipe; never raises. on_plan: the assembled plan before execution; on_step: per step."""
        t0 = time.monotonic()
        try:
            prep = self.prepare(job, live=True, t0=t0)
            if prep.report is not None:
                return prep.report
            plan = prep.assembled
            if job.done and job.signature and tuple(job.signature) != signature(plan):
                return self._end('failed', 'cannot resume: the plan differs from the journaled one (parser, '
                                 'reasoner or plan model changed)', FAILED, t0)
            if on_plan is not None:
                on_plan(plan)
            return self.executor.run(plan, job.cancel, done=job.done, on_step=on_step,
                                     conclude=lambda rep: self._deviations(rep, prep.plan, prep.violations, plan))
        except Exception as exc:  # noqa: BLE001 - bad input must never crash the node
            self._log('error', f'recipe {job.recipe_id} crashed: {type(exc).__name__}: {exc}')
            return self._end('failed', f'internal error: {type(exc).__name__}: {exc}', ERROR, t0)

    def preview(self, text: str) -> tuple[dict | None, dict | None, str]:
        """The plan a run would execute, without executing it: (plan, parsed, error).

        No status is published and nothing waits for a missing server: an unavailable parser or
        reasoner is an error in the answer (this serves /bakebot/plan_recipe).
        """
        try:
            prep = self.prepare(RecipeJob('plan-preview', text), live=False)
        except _Silent as why:
            return None, None, str(why)
        except Exception as exc:  # noqa: BLE001 - bad input must never crash the node
            return None, None, f'internal error: {type(exc).__name__}: {exc}'
        if prep.report is not None and prep.plan is None:
            return None, prep.parsed, prep.report.message
        return prep.plan, prep.parsed, ''

    # -- before execution ---------------------------------------------------------------------
    def prepare(self, job: RecipeJob, live: bool = True, t0: float | None = None) -> Prepared:
        """Parse, resolve, infer, check and assemble; a Prepared with .report set when the recipe ends here."""
        t0 = time.monotonic() if t0 is None else t0
        emit = self._emit if live else (lambda _s, _m: None)

        def end(outcome: str, message: str, state: str, **kw: Any) -> Prepared:
            report = self._end(outcome, message, state, t0) if live else RunReport(outcome, message, [])
            return Prepared(report=report, **kw)

        parsed = job.parsed
        if parsed is None:
            if not job.text.strip():
                return end('refused', 'empty recipe text', ERROR)
            emit(PARSING, f'parsing {len(job.text)} characters')
            while True:
                out = self.parser.parse(job.text, job.recipe_id)
                if out.status is CallStatus.OK:
                    parsed = dict(out.recipe)
                    break
                if out.status is CallStatus.ERROR:
                    return end('refused', f'parse error: {out.error}', ERROR)
                if not self._wait_for('the parser', self.parser.available, out.error, job.cancel, live):
                    if job.cancel.is_set():
                        return end('canceled', 'canceled while waiting for the parser', CANCELED)
                    return end('failed', f'parser unavailable: {out.error}', FAILED)
        if not parsed.get('ok', True):
            return end('refused', f"parse error: {parsed.get('error') or 'parser refused the text'}", ERROR,
                       parsed=parsed)
        if job.cancel.is_set():
            return end('canceled', 'canceled before planning', CANCELED, parsed=parsed)
        emit(PLANNING, f"resolving {len(parsed.get('verbs', []) or [])} verbs")
        resolutions = self._resolve_all(parsed, job, live)
        if isinstance(resolutions, str):
            outcome = 'canceled' if job.cancel.is_set() else 'failed'
            return end(outcome, resolutions, CANCELED if outcome == 'canceled' else FAILED, parsed=parsed)
        inf = self.inferencer()
        if inf is None:
            return end('failed', self._inferencer_error, ERROR, parsed=parsed)
        plan_obj = inf.infer(parsed, core_of=self._core_lookup(parsed, resolutions))
        violations = self._check(plan_obj, parsed, live)
        plan = plan_obj.to_dict() if hasattr(plan_obj, 'to_dict') else dict(plan_obj)
        cfg = replace(self.assembly, unsupported=frozenset(self.assembly.unsupported) | self.executor.unsupported)
        assembled = assemble(plan, parsed, resolutions, cfg, recipe_id=job.recipe_id)
        if live:
            self.last_plan = assembled
        prep = Prepared(parsed, plan, violations, assembled)
        if not any(st.sentence_index >= 0 for st in assembled.steps):
            return replace(end('refused', 'no instructions to execute: the plan has no actions', ERROR), parsed=parsed,
                           plan=plan)
        if live:
            self._log('info', f'recipe {job.recipe_id}: {len(assembled.steps)} steps:\n  ' +
                      '\n  '.join(assembled.summary()))
        if job.cancel.is_set():
            return replace(end('canceled', 'canceled before execution', CANCELED), parsed=parsed, plan=plan)
        return prep

    def _emit(self, state: str, message: str) -> None:
        try:
            self._report(StatusEvent(state, message=message, level='recipe'))
        except Exception as exc:  # noqa: BLE001
            self._log('warn', f'status not published: {exc}')

    def _wait_for(self, what: str, available: Callable[[], bool], reason: str, cancel: threading.Event,
                  live: bool) -> bool:
        if not live:
            raise _Silent(f'{what.removeprefix("the ")} unavailable: {reason}')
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

    def _resolve_all(self, parsed: dict, job: RecipeJob, live: bool) -> dict[int, Resolution] | str:
        """{verb index: Resolution}, each (lemma, object) asked once; a str says why it stopped."""
        out: dict[int, Resolution] = {}
        cache: dict[tuple[str, str], Resolution] = {}
        sentences = {int(s.get('index', i)): s.get('text', '') for i, s in enumerate(parsed.get('sentences', []) or [])}
        for i, v in enumerate(parsed.get('verbs', []) or []):
            lemma = str(v.get('lemma') or v.get('surface') or '')
            obj = next((a.get('text', '') for a in v.get('arguments', []) or [] if a.get('role') == 'object'), '')
            key = (lemma, obj)
            while key not in cache:
                r = self.reasoner.resolve(lemma, obj, sentences.get(int(v.get('sentence_index', -1)), ''))
                if r.status is not CallStatus.UNAVAILABLE:
                    cache[key] = r
                    break
                if not self._wait_for('the reasoner', self.reasoner.available, r.error, job.cancel, live):
                    if job.cancel.is_set():
                        return 'canceled while waiting for the reasoner'
                    return f'reasoner unavailable: {r.error}'
            out[int(v.get('index', i))] = cache[key]
        return out

    @staticmethod
    def _core_lookup(parsed: dict, resolutions: Mapping[int, Resolution]) -> Callable[..., Any]:
        """Sense lookup for the inferencer: the reasoner's resolution of a verb, resolved before
        inference starts (verb dict, verb index or lemma; None when unknown). It never calls a server."""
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

    def _check(self, plan_obj: Any, parsed: dict, live: bool) -> list:
        """Run the plan invariants; repair what a person can do; say what is wrong on the status."""
        if not hasattr(plan_obj, 'sentences'):
            return []
        found = checker.check(plan_obj, listed=bool(parsed.get('ingredients')))
        violations = checker.repair(plan_obj, found)
        if violations and live:
            self._emit(PLANNING, checker.format_violations(violations))
            self._log('warn', checker.format_violations(violations))
        return violations

    # -- after execution ----------------------------------------------------------------------
    @staticmethod
    def _deviations(report: RunReport, plan: dict, violations: list, assembled: AssembledPlan) -> RunReport:
        """The recipe's deviations, before the executor's own: a sentence not executed (a skipped step), an
        ingredient that never reached the dish, a plan violation left unrepaired."""
        done_ok = (SUCCEEDED, HUMAN_DONE)
        not_executed = sorted({r.sentence_index + 1 for r in report.steps
                               if r.sentence_index >= 0 and r.outcome not in done_ok})
        reached = set()
        step_of = {st.index: st for st in assembled.steps}
        for r in report.steps:
            st = step_of.get(r.step_index)
            if r.outcome in done_ok and r.sentence_index >= 0 and st is not None:   # mise en place reaches no dish
                reached.update(str(st.args[k]) for k in ('ingredient', 'object') if st.args.get(k))
        by_sentence = {int(s.get('index', i)): s for i, s in enumerate(plan.get('sentences') or [])}
        for r in report.steps:
            st = step_of.get(r.step_index)
            if r.outcome in done_ok and st is not None and st.primitive == HUMAN and r.sentence_index in by_sentence:
                reached.update(by_sentence[r.sentence_index].get('ingredients') or [])
        used_by_plan = {str(a.get('args', {}).get('ingredient') or a.get('args', {}).get('object'))
                        for s in plan.get('sentences') or [] for a in s.get('actions') or []}
        missing = [x for x in plan.get('ingredients') or [] if x not in reached and
                   (x in used_by_plan or any(v.kind == 'unused_ingredient' and f"'{x}'" in v.message
                                             for v in violations))]
        flagged = [v for v in violations if not v.repaired and v.kind != 'unused_ingredient']
        parts = []
        if not_executed:
            parts.append('sentences not executed: ' + ', '.join(map(str, not_executed)))
        if missing:
            parts.append('ingredients that never reached the dish: ' + ', '.join(missing))
        parts += [v.message for v in flagged]
        return replace(report, deviations=tuple(parts) + report.deviations)
