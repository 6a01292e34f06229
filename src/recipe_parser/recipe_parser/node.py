"""ROS 2 shell of the recipe parser (node ``recipe_parser``).

Subscribes ``/recipe/text`` (std_msgs/String); publishes one ``/recipe/parsed``
(bakebot_interfaces/ParsedRecipe, with a generated ``recipe_id``) per text and one
``/recipe/verbs`` (ActionVerb) per verb in order; serves ``/recipe/parse`` (ParseRecipe), which
answers without publishing (the executive calls it for action goals). Refused input is published
as ParsedRecipe ``ok=false`` with ``error``; the node keeps serving.

Texts wait in a bounded :class:`~recipe_parser.intake.TextIntake` (``max_queued_texts``) for one
parsing thread, so the subscription always keeps up with DDS; a text that finds the queue full is
answered ``ok=false`` ("dropped: ...") and counted. ``/diagnostics`` carries the counts at 1 Hz.
"""
from __future__ import annotations

import threading

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from std_msgs.msg import String

from bakebot_interfaces.msg import ActionVerb, ParsedRecipe
from bakebot_interfaces.srv import ParseRecipe

from .convert import failure_msg, new_recipe_id, to_msg
from .data import ParsedRecipeData
from .diagnostics import diagnostic_array, level_for
from .intake import TextIntake, diagnostic_values
from .parser import ParserConfig, RecipeParser
from .shutdown import stop_on_signals

_READ_ONLY = {'model', 'max_bytes', 'max_sentences', 'max_parse_time_s', 'spell_check',
              'include_purpose_infinitives', 'share_conjoined_objects', 'qos_depth', 'text_sub_depth',
              'max_queued_texts',
              'diagnostics_period_s'}

# the node's own parameters (the parser's are the fields of ParserConfig): name -> (default, description, read-only)
NODE_PARAMETERS = {
    'publish_verbs': (True, 'publish one ActionVerb per verb on /recipe/verbs', False),
    'qos_depth': (200, 'reliable keep-last depth of /recipe/text, /recipe/parsed, /recipe/verbs: a burst of '
                       'recipes is queued, not dropped', True),
    'text_sub_depth': (1000, 'reliable keep-last depth of the /recipe/text subscription: DDS\'s buffer in front of the '
                             'intake; a text overwritten there is lost without a trace, so it is far above a burst', True),
    'max_queued_texts': (200, 'texts waiting for the parser; beyond it a text is dropped, answered ok=false and '
                              'counted on /diagnostics', True),
    'diagnostics_period_s': (1.0, 'period of /diagnostics (received, parsed, refused, dropped, queue depth)', True),
}


class RecipeParserNode(Node):
    """Wires topics and the service to :class:`recipe_parser.parser.RecipeParser`."""

    def __init__(self):
        """Declare parameters, load spaCy once, create the topics and the service."""
        super().__init__('recipe_parser')
        d = self.declare_parameter
        c = ParserConfig()   # the parser's defaults (config/recipe_parser.yaml repeats them)
        d('model', c.model,
          ParameterDescriptor(description='spaCy model name', read_only=True))
        d('max_bytes', c.max_bytes,
          ParameterDescriptor(description='largest accepted text, bytes of UTF-8', read_only=True))
        d('max_sentences', c.max_sentences,
          ParameterDescriptor(description='most instruction sentences per text', read_only=True))
        d('max_parse_time_s', c.max_parse_time_s,
          ParameterDescriptor(description='parse time limit per text, s', read_only=True))
        d('spell_check', c.spell_check,
          ParameterDescriptor(description='spell-correct unknown verbs (pyspellchecker)',
                              read_only=True))
        d('include_purpose_infinitives', c.include_purpose_infinitives,
          ParameterDescriptor(description='"water to cover them" -> verb cover (AKG Table 4)',
                              read_only=True))
        d('share_conjoined_objects', c.share_conjoined_objects,
          ParameterDescriptor(description='"Peel and core the apple": apple for both verbs',
                              read_only=True))
        for name, (default, desc, read_only) in NODE_PARAMETERS.items():
            d(name, default, ParameterDescriptor(description=desc, read_only=read_only))
        g = self.get_parameter
        self.parser = RecipeParser(
            model=g('model').value, max_bytes=int(g('max_bytes').value),
            max_sentences=int(g('max_sentences').value),
            max_parse_time_s=float(g('max_parse_time_s').value),
            spell_check=bool(g('spell_check').value),
            include_purpose_infinitives=bool(g('include_purpose_infinitives').value),
            share_conjoined_objects=bool(g('share_conjoined_objects').value))
        self._publish_verbs = bool(g('publish_verbs').value)
        self.add_on_set_parameters_callback(self._on_set)
        qos = QoSProfile(depth=int(g('qos_depth').value), reliability=ReliabilityPolicy.RELIABLE)
        self.pub_parsed = self.create_publisher(ParsedRecipe, '/recipe/parsed', qos)
        self.pub_verbs = self.create_publisher(ActionVerb, '/recipe/verbs', qos)
        self.pub_diag = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.intake = TextIntake(int(g('max_queued_texts').value))
        self._service_calls = 0
        self._reported_dropped = 0
        # intake and service in their own groups: a long parse never stops the node taking texts from DDS
        events = SubscriptionEventCallbacks(message_lost=self._on_message_lost)
        text_qos = QoSProfile(depth=int(g('text_sub_depth').value), reliability=ReliabilityPolicy.RELIABLE)
        self.sub = self.create_subscription(String, '/recipe/text', self._on_text, text_qos,
                                            callback_group=MutuallyExclusiveCallbackGroup(),
                                            event_callbacks=events)
        self.srv = self.create_service(ParseRecipe, '/recipe/parse', self._on_parse,
                                       callback_group=MutuallyExclusiveCallbackGroup())
        self.create_timer(float(g('diagnostics_period_s').value), self._publish_diagnostics)
        self._worker = threading.Thread(target=self._parse_queued, name='recipe_parser_worker')
        self._worker.start()
        self.get_logger().info(f"recipe_parser ready (model {g('model').value}, "
                               f"up to {self.intake.max_queued} texts queued)")

    def _on_set(self, params):
        for p in params:
            if p.name in _READ_ONLY:
                return SetParametersResult(successful=False, reason=f'{p.name} is read-only')
            if p.name == 'publish_verbs':
                self._publish_verbs = bool(p.value)
        return SetParametersResult(successful=True)

    def _parse(self, text, ingredients=None) -> ParsedRecipeData:
        try:
            return self.parser.parse(text, ingredients=ingredients or None)
        except Exception as exc:  # noqa: BLE001 - the node keeps serving
            self.get_logger().error(f'parser failed: {exc!r}')
            return ParsedRecipeData.failure(text if isinstance(text, str) else '',
                                            f'internal parser error: {exc!r}')

    def _on_text(self, msg: String) -> None:
        """Hand the text to the parsing thread; a full queue answers it as dropped, with a log line."""
        if self.intake.offer(msg.data):
            return
        counts = self.intake.counts()
        self.get_logger().warning(f'/recipe/text: {counts.last_error}; {counts.dropped} dropped so far '
                                  f'of {counts.received} received', throttle_duration_sec=1.0)
        self._publish(failure_msg(msg.data, f'{counts.last_error}; the text was not parsed, send it again',
                                  new_recipe_id(), self.get_clock().now().to_msg()))

    def _on_message_lost(self, info) -> None:
        self.intake.note_transport_loss(info.total_count_change)
        self.get_logger().error(f'/recipe/text: DDS lost {info.total_count_change} texts '
                                f'({info.total_count} in all) before the parser got them')

    def _parse_queued(self) -> None:
        """The parsing thread: one text at a time, in arrival order, each answered on /recipe/parsed."""
        while True:
            text = self.intake.take(timeout_s=0.5)
            if text is None:
                if self.intake.closed:
                    return
                continue
            data = self._parse(text)
            self.intake.finish(data.ok, data.error)
            out = to_msg(data, new_recipe_id(), self.get_clock().now().to_msg())
            if not self._publish(out):
                return
            if data.ok:
                self.get_logger().info(f'{out.recipe_id}: {len(out.verbs)} verbs in '
                                       f'{len(out.sentences)} sentences ({data.parse_time_s:.3f} s)')
                if self._publish_verbs:
                    for v in out.verbs:
                        self.pub_verbs.publish(v)
            else:
                self.get_logger().warning(f'{out.recipe_id}: refused: {data.error}')

    def _publish(self, msg: ParsedRecipe) -> bool:
        """Publish on /recipe/parsed; False once the node is shutting down."""
        try:
            self.pub_parsed.publish(msg)
            return True
        except Exception:  # noqa: BLE001 - the context is gone: shutdown is under way
            return False

    def _publish_diagnostics(self) -> None:
        counts = self.intake.counts()
        level, message = level_for(counts.dropped - self._reported_dropped, counts.queued, self.intake.max_queued)
        self._reported_dropped = counts.dropped
        values = diagnostic_values(counts, queue_limit=self.intake.max_queued, service_calls=self._service_calls)
        self.pub_diag.publish(diagnostic_array(self.get_clock().now().to_msg(), 'recipe_parser: text intake',
                                               level, message, values))

    def shutdown(self, timeout_s: float = 5.0) -> None:
        """Stop taking texts, answer the queued ones as dropped, let the parsing thread finish its text."""
        left = self.intake.close()
        for text in left:
            self._publish(failure_msg(text, 'dropped: the parser shut down before parsing it', new_recipe_id(),
                                      self.get_clock().now().to_msg()))
        if left:
            self.get_logger().warning(f'shutting down: {len(left)} queued texts answered as dropped')
        self._worker.join(timeout=timeout_s)
        self._publish_diagnostics()

    def _on_parse(self, request, response):
        self._service_calls += 1
        data = self._parse(request.text, list(request.ingredients))
        response.recipe = to_msg(data, request.recipe_id or new_recipe_id(),
                                 self.get_clock().now().to_msg())
        self.get_logger().debug(f'/recipe/parse {response.recipe.recipe_id}: ok={data.ok}')
        return response


def main(args=None) -> int:
    """Run the node until SIGINT/SIGTERM; any number of them during the stop still ends with exit 0."""
    stop = stop_on_signals()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node = None
    executor = MultiThreadedExecutor(num_threads=3)
    try:
        node = RecipeParserNode()
        executor.add_node(node)
        while not stop.is_set():   # spun here, not in a daemon thread: nothing is inside rclpy at exit
            executor.spin_once(timeout_sec=0.2)
    except ExternalShutdownException:
        pass
    finally:
        if node is not None:
            node.shutdown()
        executor.shutdown(timeout_sec=2.0)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
