"""Fake /recipe/parse and /akg/resolve_action for the executive's node tests (toy parser, fixed AKG table)."""
import sys

from fake_inference import simple_parse
from fixtures import AKG_TABLE
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

from bakebot_interfaces.msg import ActionArgument, ActionVerb, ParsedRecipe, RecipeSentence
from bakebot_interfaces.srv import ParseRecipe, ResolveAction

from bakebot_executive.convert import param_to_msg


def to_msg(d):
    m = ParsedRecipe(recipe_id=d['recipe_id'], text=d['text'], ok=d['ok'], error=d['error'])
    for s in d.get('sentences', []):
        m.sentences.append(RecipeSentence(index=s['index'], step_index=s['step_index'], text=s['text']))
    for v in d.get('verbs', []):
        args = [ActionArgument(role=a['role'], text=a['text']) for a in v['arguments']]
        m.verbs.append(ActionVerb(recipe_id=d['recipe_id'], index=v['index'], sentence_index=v['sentence_index'],
                                  surface=v['surface'], lemma=v['lemma'], arguments=args))
    return m


class FakeServices(Node):
    def __init__(self):
        super().__init__('fake_parser_reasoner')
        self.create_service(ParseRecipe, '/recipe/parse', self.parse)
        self.create_service(ResolveAction, '/akg/resolve_action', self.resolve)

    def parse(self, req, resp):
        resp.recipe = to_msg(simple_parse(req.text, req.recipe_id))
        return resp

    def resolve(self, req, resp):
        r = AKG_TABLE.get(req.verb)
        resp.ok = True
        resp.verb = req.verb
        if r is None:
            resp.match_kind = 'none'
            return resp
        resp.action_core, resp.action_group, resp.match_kind, resp.score = \
            r.action_core, r.action_group, r.match_kind, r.score
        resp.parameters = [param_to_msg(p) for p in r.parameters]
        return resp


def main():
    rclpy.init()
    node = FakeServices()
    print('READY', flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
