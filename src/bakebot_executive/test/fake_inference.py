"""A stand-in for bakebot_executive.inference.PlanInferencer (same interface) for the tests.

Maps each parsed verb to primitives with a fixed table, so tests control the plan exactly.
"""
from fixtures import afghan_plan

TABLE = {
    'pour': 'pour', 'add': 'pour', 'mix': 'mix', 'stir': 'mix', 'beat': 'mix', 'bake': 'bake',
    'preheat': 'preheat', 'scrape': 'scrape', 'chop': 'human',
}


class FakePlan:
    """RecipePlan-like."""

    def __init__(self, d):
        self._d = d

    def to_dict(self):
        return self._d


class FakeInferencer:
    """infer(parsed, core_of=...) -> plan; 'Afghan' texts give Fig. 4's plan."""

    def __init__(self):
        self.core_calls = []

    @staticmethod
    def load_default():
        return FakeInferencer()

    def infer(self, parsed, core_of=None, ingredients=None):
        if 'Soften butter' in parsed.get('text', ''):
            return FakePlan(afghan_plan())
        sentences = []
        for s in parsed.get('sentences', []):
            acts = []
            for v in parsed.get('verbs', []):
                if v.get('sentence_index') != s['index']:
                    continue
                core = core_of(v['lemma']) if core_of else None
                self.core_calls.append((v['lemma'], core))
                prim = TABLE.get(v['lemma'], 'human')
                args = {}
                if prim == 'pour':
                    obj = next((a['text'] for a in v.get('arguments', []) if a['role'] == 'object'), 'x')
                    args = {'ingredient': obj, 'destination': 'mixing_bowl'}
                if prim == 'human':
                    args = {'instruction': s['text'], 'verb': v['lemma'], 'reason': 'no primitive'}
                acts.append({'primitive': prim, 'args': args, 'verb_index': v['index'], 'akg_core': core})
            sentences.append({'index': s['index'], 'text': s['text'], 'actions': acts})
        return FakePlan({'sentences': sentences, 'ingredients': []})


def load_default():
    """Factory used by the node's `inferencer` parameter in the node tests."""
    return FakeInferencer()


def simple_parse(text, recipe_id=''):
    """A toy parser: sentences split at '.', first word = verb lemma, second word = object."""
    if 'PARSE-ERROR' in text:
        return {'recipe_id': recipe_id, 'text': text, 'ok': False, 'error': 'refused: test input'}
    sentences, verbs = [], []
    for i, part in enumerate(p.strip() for p in text.split('.') if p.strip()):
        sentences.append({'index': i, 'text': part + '.', 'step_index': i})
        words = part.split()
        args = [{'role': 'object', 'text': words[1].lower(), 'has_value': False}] if len(words) > 1 else []
        verbs.append({'index': len(verbs), 'sentence_index': i, 'lemma': words[0].lower(),
                      'surface': words[0], 'arguments': args})
    return {'recipe_id': recipe_id, 'text': text, 'ok': True, 'error': '', 'ingredients': [],
            'sentences': sentences, 'verbs': verbs}
