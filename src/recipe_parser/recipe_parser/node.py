"""ROS 2 shell of the recipe parser (node ``recipe_parser``).

Subscribes ``/recipe/text`` (std_msgs/String); publishes one ``/recipe/parsed``
(bakebot_interfaces/ParsedRecipe, with a generated ``recipe_id``) per text and one
``/recipe/verbs`` (ActionVerb) per verb in order; serves ``/recipe/parse`` (ParseRecipe), which
answers without publishing (the executive calls it for action goals). Refused input is published
as ParsedRecipe ``ok=false`` with ``error``; the node keeps serving.
"""
from __future__ import annotations

import rclpy
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

from bakebot_interfaces.msg import ActionVerb, ParsedRecipe
from bakebot_interfaces.srv import ParseRecipe

from .convert import new_recipe_id, to_msg
from .data import ParsedRecipeData
from .parser import ParserConfig, RecipeParser

_READ_ONLY = {'model', 'max_bytes', 'max_sentences', 'max_parse_time_s', 'spell_check',
              'include_purpose_infinitives', 'share_conjoined_objects', 'qos_depth'}

# the node's own parameters (the parser's are the fields of ParserConfig): name -> (default, description, read-only)
NODE_PARAMETERS = {
    'publish_verbs': (True, 'publish one ActionVerb per verb on /recipe/verbs', False),
    'qos_depth': (200, 'reliable keep-last depth of /recipe/text, /recipe/parsed, /recipe/verbs: a burst of '
                       'recipes is queued, not dropped', True),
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
        self.sub = self.create_subscription(String, '/recipe/text', self._on_text, qos)
        self.srv = self.create_service(ParseRecipe, '/recipe/parse', self._on_parse)
        self.get_logger().info(f"recipe_parser ready (model {g('model').value})")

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
        data = self._parse(msg.data)
        out = to_msg(data, new_recipe_id(), self.get_clock().now().to_msg())
        self.pub_parsed.publish(out)
        if data.ok:
            self.get_logger().info(f'{out.recipe_id}: {len(out.verbs)} verbs in '
                                   f'{len(out.sentences)} sentences ({data.parse_time_s:.3f} s)')
            if self._publish_verbs:
                for v in out.verbs:
                    self.pub_verbs.publish(v)
        else:
            self.get_logger().warn(f'{out.recipe_id}: refused: {data.error}')

    def _on_parse(self, request, response):
        data = self._parse(request.text, list(request.ingredients))
        response.recipe = to_msg(data, request.recipe_id or new_recipe_id(),
                                 self.get_clock().now().to_msg())
        self.get_logger().debug(f'/recipe/parse {response.recipe.recipe_id}: ok={data.ok}')
        return response


def main(args=None) -> None:
    """Run the node until shutdown."""
    rclpy.init(args=args)
    node = None
    try:
        node = RecipeParserNode()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
