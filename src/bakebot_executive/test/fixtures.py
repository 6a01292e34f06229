"""Shared test fixtures: the Afghan Biscuits plan (BakeBot Fig. 4) and AKG resolutions."""
from bakebot_executive.ports import CallStatus, Resolution
from bakebot_executive.primitives import Param

AFGHAN_TEXT = ('Soften butter. Add sugar and beat to a cream. Add flour and cocoa. '
               'Add cornflakes last so as not to crush them. Put spoonfuls on a greased oven tray. '
               'Bake about 15 minutes at 180C.')


def afghan_plan() -> dict:
    """RecipePlan.to_dict() of Fig. 4's sequence (as the inference half emits it)."""
    def act(p, args=None, v=None, core=''):
        return {'primitive': p, 'args': args or {}, 'verb_index': v, 'akg_core': core}
    return {'sentences': [
        {'index': 0, 'text': 'Soften butter.', 'actions': [
            act('pour', {'ingredient': 'butter', 'destination': 'mixing_bowl'}, 0, 'Pouring'),
            act('mix', {'container': 'mixing_bowl'}, 0, 'Mixing')]},
        {'index': 1, 'text': 'Add sugar and beat to a cream.', 'actions': [
            act('pour', {'ingredient': 'sugar', 'destination': 'mixing_bowl'}, 1, 'Pouring'),
            act('mix', {'container': 'mixing_bowl'}, 2, 'Mixing')]},
        {'index': 2, 'text': 'Add flour and cocoa.', 'actions': [
            act('pour', {'ingredient': 'flour'}, 3, 'Pouring'),
            act('pour', {'ingredient': 'cocoa'}, 3, 'Pouring')]},
        {'index': 3, 'text': 'Add cornflakes last so as not to crush them.', 'actions': [
            act('pour', {'ingredient': 'cornflakes'}, 4, 'Pouring'),
            act('mix', {}, 4, 'Mixing')]},
        {'index': 4, 'text': 'Put spoonfuls on a greased oven tray.', 'actions': [
            act('scrape', {'source': 'mixing_bowl', 'destination': 'cookie_sheet'}, 6, 'PickAndPlace'),
            act('preheat', {'temperature_c': 180.0}, None, '')]},
        {'index': 5, 'text': 'Bake about 15 minutes at 180C.', 'actions': [
            act('bake', {'container': 'cookie_sheet', 'duration_s': 900.0, 'temperature_c': 180.0}, 7,
                'CookAndCool')]},
    ]}


def afghan_parsed() -> dict:
    """A ParsedRecipe dict for the text (verbs only as far as the executive reads them)."""
    lemmas = ['soften', 'add', 'beat', 'add', 'add', 'crush', 'put', 'bake']
    sent = [0, 1, 1, 2, 3, 3, 4, 5]
    return {'recipe_id': 'afghan', 'text': AFGHAN_TEXT, 'ok': True, 'error': '', 'ingredients': [],
            'sentences': [], 'verbs': [{'index': i, 'sentence_index': s, 'lemma': lem, 'surface': lem,
                                        'arguments': []} for i, (lem, s) in enumerate(zip(lemmas, sent))]}


def resolution(verb, core, group, params=(), kind='direct'):
    """A successful AKG resolution."""
    return Resolution(CallStatus.OK, verb, core, group, kind, 1.0, tuple(params))


POUR_PARAMS = (Param.number('pouring_angle_max', 0.7854, 'rad', 'akg:Pouring'),
               Param.number('pouring_duration', 2.0, 's', 'akg:Pouring'))
MIX_PARAMS = (Param.symbol('motion', 'beating', 'akg:Beating'),
              Param.number('radius_fraction_max', 0.7, '1', 'akg:Beating'),
              Param.number('repetitions', 20, '1', 'akg:Beating'))

AKG_TABLE = {
    'soften': resolution('soften', 'Mixing', 'Stirring', MIX_PARAMS, 'similarity'),
    'add': resolution('add', 'Pouring', 'Pouring', POUR_PARAMS),
    'beat': resolution('beat', 'Mixing', 'Beating', MIX_PARAMS),
    'put': resolution('put', 'PickAndPlace', 'Placing'),
    'bake': resolution('bake', 'CookAndCool', 'Baking'),
}


def afghan_resolutions() -> dict:
    """{verb index: Resolution} for afghan_parsed()."""
    from fakes import FakeReasoner
    r = FakeReasoner(AKG_TABLE)
    return {v['index']: r.resolve(v['lemma']) for v in afghan_parsed()['verbs']}
