"""akg_reasoner node: /akg/resolve_action (ResolveAction) and /akg/query (QueryGraph) over the AKG.

The node only converts messages and wires parameters; the reasoning lives in akg_reasoner.reasoner.
``/diagnostics`` (diagnostic_msgs/DiagnosticArray) every ``diagnostics_period_s``: requests received, answered,
refused and failed, the last error (akg_reasoner.diagnostics).
"""
from __future__ import annotations

import time
from dataclasses import fields

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from bakebot_interfaces.msg import ActionParameter, QueryRow
from bakebot_interfaces.srv import QueryGraph, ResolveAction
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from recipe_parser.diagnostics import diagnostic_array
from recipe_parser.shutdown import stop_on_signals

from .diagnostics import ReasonerDiagnostics
from .reasoner import Reasoner, ReasonerConfig

DESCRIPTIONS = {
    'prefixes': 'prefixes trimmed when the rest of the word is a lexicon verb',
    'spell_check': 'correct a word that is no English verb to the one lexicon verb one edit away',
    'wordnet_enabled': 'load WordNet (lemmas, spelling, morphology; the synonym stage needs it)',
    'synonym_stage_enabled': 'place verbs by WordNet senses (off: < 90% precise on a held-out fold)',
    'wordnet_index_senses': 'senses of each lexicon verb indexed',
    'wordnet_query_senses': 'senses of an unknown verb looked at',
    'wordnet_hypernym_depth': 'hypernym levels walked',
    'wordnet_wup_threshold': 'Wu-Palmer similarity needed for a WordNet match (1)',
    'wordnet_max_hyponyms': 'hub filter for hypernym matches (0 = off)',
    'embedding_enabled': 'use the embedding similarity stage',
    'embedding_backend': 'table | minilm | auto',
    'similarity_threshold': 'cosine similarity needed for a similarity match (1), calibrated by akg-eval',
    'llm_enabled': 'use the OpenAI-compatible LLM stage',
    'llm_base_url': 'OpenAI-compatible base URL, e.g. http://127.0.0.1:8000/v1',
    'llm_model': 'model name sent to the endpoint',
    'llm_api_key_env': 'environment variable that holds the API key',
    'llm_timeout_s': 'timeout of one LLM request (s)',
    'llm_cache_path': 'Turtle file the LLM answers persist to ("" = memory only)',
    'max_verb_chars': 'longest verb accepted (characters)',
    'max_object_chars': 'longest object accepted (characters)',
    'max_context_chars': 'longest context accepted (characters)',
    'query_max_rows': 'row limit of /akg/query (rows)',
    'query_timeout_s': 'time limit of /akg/query (s)',
    'cache_size': 'verbs whose placement is memoized',
}
RUNTIME = {'similarity_threshold', 'query_max_rows', 'query_timeout_s'}


def resolution_to_response(res, response: ResolveAction.Response) -> ResolveAction.Response:
    """Fill a ResolveAction response from a Resolution."""
    response.ok = bool(res.ok)
    response.error = res.error
    response.verb = res.verb
    response.action_core = res.action_core
    response.action_group = res.action_group
    response.match_kind = res.match_kind
    response.score = float(res.score)
    response.parameters = [
        ActionParameter(name=p.name, value=p.value, has_numeric=p.numeric is not None,
                        numeric_value=float(p.numeric) if p.numeric is not None else 0.0,
                        unit=p.unit, source=p.source)
        for p in res.parameters]
    response.prior_tasks = list(res.prior_tasks)
    response.explanation = res.explanation
    response.non_action = res.non_action
    return response


class AkgReasonerNode(Node):
    """ROS shell around Reasoner."""

    def __init__(self):
        super().__init__('akg_reasoner')
        defaults = ReasonerConfig()
        values = {}
        for f in fields(ReasonerConfig):
            default = getattr(defaults, f.name)
            if isinstance(default, tuple):
                default = list(default)
            desc = ParameterDescriptor(description=DESCRIPTIONS.get(f.name, f.name),
                                       read_only=f.name not in RUNTIME)
            if f.name == 'similarity_threshold':
                desc.floating_point_range = [FloatingPointRange(from_value=0.0, to_value=1.0)]
            if f.name == 'query_max_rows':
                desc.integer_range = [IntegerRange(from_value=1, to_value=100000)]
            value = self.declare_parameter(f.name, default, desc).value
            values[f.name] = list(value) if isinstance(value, (list, tuple)) else value
        self.executor_threads = int(self.declare_parameter('executor_threads', 1, ParameterDescriptor(
            description='1: single-threaded executor (lowest latency; a query may delay resolves up to '
                        'query_timeout_s); >1: resolve and query served in parallel', read_only=True,
            integer_range=[IntegerRange(from_value=1, to_value=8)])).value)
        diag_period = float(self.declare_parameter('diagnostics_period_s', 1.0, ParameterDescriptor(
            description='period of /diagnostics (s); 0 disables', read_only=True,
            floating_point_range=[FloatingPointRange(from_value=0.0, to_value=60.0)])).value)
        self.diag = ReasonerDiagnostics()
        t0 = time.perf_counter()
        try:
            self.reasoner = Reasoner.from_default_graph(**values)
        except (ValueError, ImportError) as exc:
            self.get_logger().error(f'bad reasoner configuration ({exc}); starting with the LLM stage off '
                                    f'and the embedding table backend')
            values.update(llm_enabled=False, embedding_backend='table')
            self.reasoner = Reasoner.from_default_graph(**values)
        self.add_on_set_parameters_callback(self._validate)
        self.add_post_set_parameters_callback(self._apply)
        self._resolve_group = MutuallyExclusiveCallbackGroup()
        self._query_group = MutuallyExclusiveCallbackGroup()
        self.create_service(ResolveAction, '/akg/resolve_action', self._on_resolve, callback_group=self._resolve_group)
        self.create_service(QueryGraph, '/akg/query', self._on_query, callback_group=self._query_group)
        self._diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        if diag_period > 0:
            self.create_timer(diag_period, self._publish_diagnostics)
        self.get_logger().info(
            f'AKG loaded: {self.reasoner.graph_size()} triples, {len(self.reasoner.index.groups)} action groups, '
            f'{len(self.reasoner.index.lexicon)} verbs; embedding backend '
            f"{self.reasoner._embedder.name if self.reasoner._embedder else 'off'}; "
            f"LLM {'on' if self.reasoner.llm else 'off'}; ready in {time.perf_counter() - t0:.1f} s")

    def _validate(self, params) -> SetParametersResult:
        for p in params:
            if p.name == 'similarity_threshold' and not 0.0 <= float(p.value) <= 1.0:
                return SetParametersResult(successful=False, reason='similarity_threshold must be in [0, 1]')
            if p.name == 'query_timeout_s' and float(p.value) <= 0.0:
                return SetParametersResult(successful=False, reason='query_timeout_s must be > 0')
        return SetParametersResult(successful=True)

    def _apply(self, params) -> None:
        for p in params:
            if p.name in RUNTIME:
                setattr(self.reasoner.config, p.name, p.value)
                self.reasoner._cache.clear()
                self.get_logger().info(f'{p.name} = {p.value}')

    def _publish_diagnostics(self) -> None:
        level, message = self.diag.level()
        self._diag_pub.publish(diagnostic_array(self.get_clock().now().to_msg(), f'{self.get_name()}: requests',
                                                level, message, self.diag.values(), hardware_id='akg'))

    def _on_resolve(self, request, response):
        self.diag.received('resolve')
        try:
            res = self.reasoner.resolve(request.verb, request.object, request.context)
        except Exception as exc:  # noqa: BLE001 - the service must answer, whatever happens
            self.get_logger().error(f'resolve failed: {exc!r}')
            self.diag.failed('resolve', repr(exc))
            response.ok = False
            response.match_kind = 'none'
            response.error = f'internal error: {exc}'
            response.explanation = response.error
            return response
        if res.match_kind == 'none':
            self.get_logger().debug(f'unplaced verb {res.input_verb!r}: {res.explanation}')
        self.diag.answered('resolve', bool(res.ok), res.error)
        return resolution_to_response(res, response)

    def _on_query(self, request, response):
        self.diag.received('query')
        try:
            qr = self.reasoner.query(request.query, int(request.max_rows), float(request.timeout_s))
        except Exception as exc:  # noqa: BLE001 - the service must answer, whatever happens
            self.get_logger().error(f'query failed: {exc!r}')
            self.diag.failed('query', repr(exc))
            response.ok = False
            response.error = f'internal error: {exc}'
            return response
        self.diag.answered('query', bool(qr.ok), qr.error)
        response.ok = qr.ok
        response.error = qr.error
        response.columns = qr.columns
        response.rows = [QueryRow(values=r) for r in qr.rows]
        response.truncated = qr.truncated
        if not qr.ok:
            self.get_logger().warn(f'query refused: {qr.error}')
        return response


def main(args=None) -> int:
    """Run the akg_reasoner node until SIGINT/SIGTERM; any number of them during the stop still ends with 0."""
    stop = stop_on_signals()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node = executor = None
    try:
        node = AkgReasonerNode()
        executor = (SingleThreadedExecutor() if node.executor_threads <= 1
                    else MultiThreadedExecutor(num_threads=node.executor_threads))
        executor.add_node(node)
        while not stop.is_set():     # spun in the main thread: nothing is inside rclpy when Python exits
            executor.spin_once(timeout_sec=0.2)
    except ExternalShutdownException:
        pass
    finally:
        if executor is not None:
            executor.shutdown(timeout_sec=2.0)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
