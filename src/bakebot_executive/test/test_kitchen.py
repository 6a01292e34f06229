"""Kitchen state/action space: BakeBot 4.1 rules, AKG extensions, negative cases."""
import pytest

from bakebot_executive import kitchen as K


def state(*ings):
    return K.KitchenState.initial(ings or ('butter', 'sugar', 'flour'))


def prims(actions):
    return {a.primitive for a in actions}


def test_initial_state_is_mise_en_place():
    s = state()
    assert s.unused == ('butter', 'sugar', 'flour')
    assert s.bowl == () and s.sheet == () and s.oven_temp_c is None
    with pytest.raises(ValueError):
        K.KitchenState.initial(['butter', ''])


def test_empty_kitchen_offers_only_pours_and_setup():
    acts = K.available_actions(state())
    assert {a.arg['ingredient'] for a in acts if a.primitive == 'pour'} == {'butter', 'sugar', 'flour'}
    # cannot mix or scrape an empty bowl, cannot bake an empty sheet, no preheat without a temperature
    assert not prims(acts) & {'mix', 'scrape', 'bake', 'preheat', 'wait'}
    assert 'grease' in prims(acts) and 'human' in prims(acts)


def test_cannot_mix_empty_bowl_or_bake_empty_sheet():
    s = state()
    with pytest.raises(ValueError):
        K.apply(s, K.mix())
    with pytest.raises(ValueError):
        K.apply(s, K.scrape())
    with pytest.raises(ValueError):
        K.apply(s, K.bake(s, 900))
    with pytest.raises(ValueError):
        K.apply(s, K.pour('chocolate'))  # not in the mise en place


def test_pour_mix_scrape_bake_sequence():
    s = state()
    s = K.run(s, [K.pour('butter'), K.pour('sugar')])
    assert s.unused == ('flour',) and s.bowl == ('butter', 'sugar') and not s.bowl_mixed
    with pytest.raises(ValueError):
        K.apply(s, K.pour('butter'))  # already poured
    s = K.apply(s, K.mix())
    assert s.bowl_mixed
    s = K.apply(s, K.scrape())
    assert s.bowl == () and s.sheet == ('butter', 'sugar')
    assert 'mix' not in prims(K.available_actions(s))
    s = K.apply(s, K.preheat(180))
    assert s.oven_temp_c == 180
    bake = K.bake(s, 900)
    assert bake.arg == {'container': 'cookie_sheet', 'duration_s': 900, 'temperature_c': 180}
    s = K.apply(s, bake)
    assert s.sheet_baked


def test_preheat_needs_a_new_temperature():
    s = K.apply(state(), K.preheat(180))
    assert not K.applicable(s, K.preheat(180))
    assert K.applicable(s, K.preheat(200))
    opts = K.ActionOptions(temperature_c=180)
    assert 'preheat' not in prims(K.available_actions(s, opts))


def test_grease_only_an_empty_ungreased_sheet():
    s = state()
    s2 = K.apply(s, K.grease())
    assert s2.sheet_greased and not K.applicable(s2, K.grease())
    full = K.run(s, [K.pour('butter'), K.scrape()])
    assert not K.applicable(full, K.grease())


def test_cutting_prior_tasks():
    s = state('apples', 'strawberries')
    opts = K.ActionOptions(mentioned=('apples', 'strawberries'))
    acts = K.available_actions(s, opts)
    names = {(a.primitive, a.arg.get('ingredient')) for a in acts}
    assert ('slice', 'apples') in names and ('halve', 'strawberries') in names
    # dice needs julienne needs slice; quarter needs halve
    assert ('dice', 'apples') not in names and ('julienne', 'apples') not in names
    assert ('quarter', 'strawberries') not in names
    with pytest.raises(ValueError):
        K.apply(s, K.ingredient_op('dice', 'apples'))
    s = K.run(s, [K.ingredient_op('slice', 'apples'), K.ingredient_op('julienne', 'apples'),
                  K.ingredient_op('dice', 'apples'), K.ingredient_op('halve', 'strawberries'),
                  K.ingredient_op('quarter', 'strawberries')])
    assert s.done('apples', 'dice') and s.done('strawberries', 'quarter')
    assert 'apples' in s.board and 'apples' in s.unused  # cut on the board, still to be poured
    with pytest.raises(ValueError):
        K.apply(s, K.ingredient_op('slice', 'apples'))  # not twice


def test_cut_ops_only_for_mentioned_unused_ingredients():
    s = state('apples', 'flour')
    acts = K.available_actions(s, K.ActionOptions(mentioned=('apples',)))
    assert all(a.arg.get('ingredient') != 'flour' for a in acts if a.primitive in K.CUT_PRIOR)
    poured = K.apply(s, K.pour('apples'))
    acts = K.available_actions(poured, K.ActionOptions(mentioned=('apples',)))
    assert not prims(acts) & set(K.CUT_PRIOR)


def test_sprinkle_goes_to_sheet_once_it_holds_food():
    s = state('flour', 'sugar')
    assert K.sprinkle(s, 'sugar').arg['destination'] == 'mixing_bowl'
    s = K.run(s, [K.pour('flour'), K.scrape()])
    a = K.sprinkle(s, 'sugar')
    assert a.arg['destination'] == 'cookie_sheet'
    assert K.apply(s, a).sheet == ('flour', 'sugar')


def test_cool_targets_and_wait_needs_duration():
    s = state()
    assert K.cool(s).arg == {}
    s = K.apply(s, K.pour('butter'))
    assert K.cool(s, 'refrigerate', 3600).arg == {'object': 'mixing_bowl', 'duration_s': 3600}
    s = K.apply(s, K.scrape())
    assert K.cool(s).arg == {'object': 'cookie_sheet'}
    assert 'wait' not in prims(K.available_actions(s))
    assert 'wait' in prims(K.available_actions(s, K.ActionOptions(duration_s=600)))


def test_place_preconditions():
    s = state('strawberries')
    assert not K.applicable(s, K.place('mixing_bowl', 'table'))  # nothing in the bowl
    s2 = K.apply(s, K.place('strawberries', 'cutting_board'))
    assert 'strawberries' in s2.board
    assert not K.applicable(s2, K.place('strawberries', 'cutting_board'))


def test_human_and_signature():
    h = K.human('Knead the dough.', 'knead', "no robot primitive for 'knead'")
    assert h.signature() == ('human',) == K.human('other text').signature()
    assert K.apply(state(), h) == state()
    with pytest.raises(ValueError):
        K.Action.make('fly')


def test_state_is_immutable():
    s = state()
    with pytest.raises(Exception):
        s.bowl = ('x',)
    K.apply(s, K.pour('butter'))
    assert s.bowl == ()


from hypothesis import given, settings, strategies as st  # noqa: E402


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(min_value=0, max_value=200), max_size=25),
       st.sampled_from([None, 180.0]), st.sampled_from([None, 600.0]))
def test_random_walks_only_take_applicable_actions(choices, temp, dur):
    """Every offered action is applicable, applying it never raises, ingredients are conserved."""
    s = K.KitchenState.initial(['butter', 'sugar', 'apples', 'flour'])
    opts = K.ActionOptions(mentioned=('apples', 'sugar'), temperature_c=temp, duration_s=dur)
    for c in choices:
        acts = K.available_actions(s, opts)
        assert acts and all(K.applicable(s, a) for a in acts)
        s = K.apply(s, acts[c % len(acts)])
        placed = list(s.unused) + list(s.bowl) + list(s.sheet)
        assert sorted(placed) == sorted(['butter', 'sugar', 'apples', 'flour'])
