"""The failure patterns of plans on real recipes (issue: plans that follow real recipes), and variants.

Each runs the product's pipeline (recipe_parser + in-process AKG reasoner + grounding + the committed
weights) and checks what a baker would check: the bake is not dropped, no ingredient is lost or
invented, what the robot cannot do goes to a person, and the plan invariants hold.
"""
import pytest

from bakebot_executive import checker
from bakebot_executive.cli import plan_text


def prims(plan, i=None):
    sents = plan.sentences if i is None else [plan.sentences[i]]
    return [a.primitive for s in sents for a in s.actions]


def poured(plan, i=None):
    sents = plan.sentences if i is None else [plan.sentences[i]]
    return [a.args.get('ingredient') for s in sents for a in s.actions if a.primitive in ('pour', 'sprinkle')]


def test_pour_into_pan_and_bake_keeps_the_bake():
    plan = plan_text('Mix the flour and sugar. Pour the batter into the pan and bake for 30 minutes.',
                     ingredients=['flour', 'sugar'])
    assert prims(plan, 1) == ['scrape', 'bake']
    assert plan.sentences[1].actions[-1].args['duration_s'] == 1800


@pytest.mark.parametrize('sentence,temp,duration', [
    ('Pour into a buttered dish and bake at 200°C for 15-20 minutes.', 200, 900),
    ('Spoon the mixture into the tin and bake at 180 C for 25 minutes.', 180, 1500),
])
def test_bake_with_temperature_preheats_and_bakes(sentence, temp, duration):
    plan = plan_text('Beat the butter and sugar. ' + sentence, ingredients=['butter', 'sugar'])
    acts = plan.sentences[1].actions
    assert [a.primitive for a in acts] == ['scrape', 'preheat', 'bake']
    assert acts[1].args['temperature_c'] == temp and acts[2].args['duration_s'] == duration


def test_bake_with_nothing_to_bake_goes_to_a_person_with_the_reason():
    plan = plan_text('Bake for 30 minutes at 180 C.')
    acts = plan.sentences[0].actions
    assert acts[-1].primitive == 'human' and 'nothing on the cookie sheet' in acts[-1].args['reason']
    assert not [v for v in checker.check(plan, listed=False) if v.kind == 'dropped_step']


def test_ingredient_lines_without_quantities_are_ingredients():
    text = 'Ingredients\n2 cups flour\npinch of salt\nsalt to taste\n1 cup sugar\n\nMix all ingredients together.'
    plan = plan_text(text)
    assert 'salt' in plan.ingredients
    assert sorted(poured(plan)) == sorted(plan.ingredients)


def test_mix_everything_pours_every_unused_ingredient():
    plan = plan_text('Mix everything together.', ingredients=['flour', 'sugar', 'eggs', 'milk'])
    assert poured(plan) == ['flour', 'sugar', 'eggs', 'milk'] and prims(plan)[-1] == 'mix'


def test_sift_together_pours_all_three():
    plan = plan_text('Sift together the flour, the baking powder and the salt.',
                     ingredients=['flour', 'baking powder', 'salt', 'eggs'])
    assert poured(plan) == ['flour', 'baking_powder', 'salt']


def test_stir_into_bananas_pours_no_eggs():
    plan = plan_text('Stir the melted butter into the mashed bananas.',
                     ingredients=['butter', 'bananas', 'eggs'])
    assert 'eggs' not in poured(plan) and set(poured(plan)) == {'butter', 'bananas'}


def test_beat_to_a_cream_pours_no_cream():
    plan = plan_text('Add sugar and beat to a cream.', ingredients=['butter', 'sugar', 'cream'])
    assert poured(plan) == ['sugar'] and prims(plan) == ['pour', 'mix']


def test_several_quantities_in_one_sentence():
    plan = plan_text('Add 2 1/2 cups (300 g) of flour, 1/2 tsp salt and 3 large eggs.',
                     ingredients=['flour', 'salt', 'eggs'])
    assert poured(plan) == ['flour', 'salt', 'eggs']


@pytest.mark.parametrize('sentence', ['Blorp the flour.', 'Roll the dough out.', 'Punch down and divide.',
                                      'Cut into rounds.', 'Knead the dough for 5 minutes.',
                                      'Frost the cake.'])
def test_what_the_robot_cannot_do_goes_to_a_person(sentence):
    plan = plan_text('Mix the flour and butter. ' + sentence, ingredients=['flour', 'butter'])
    acts = plan.sentences[1].actions
    assert [a.primitive for a in acts] == ['human'], acts
    assert acts[0].args['reason']


def test_peel_core_and_slice_keeps_the_core():
    plan = plan_text('Peel, core and slice the apples.', ingredients=['apples'])
    assert prims(plan) == ['peel', 'core', 'slice']


def test_long_second_person_sentence():
    plan = plan_text('You mix the butter and the sugar. You pour the batter into the tin, you smooth the '
                     'top and you bake it for about 50 minutes.', ingredients=['butter', 'sugar'])
    assert 'scrape' in prims(plan, 1) and 'bake' in prims(plan, 1)
    assert plan.sentences[1].actions[prims(plan, 1).index('bake')].args['duration_s'] == 3000


def test_no_action_sentences_say_why():
    plan = plan_text('Mix the flour and sugar. Makes 24. Enjoy!', ingredients=['flour', 'sugar'])
    assert [s.actions for s in plan.sentences[1:]] == [[], []]
    assert all(s.no_action_reason for s in plan.sentences[1:])
    assert checker.check(plan, listed=True) == []


def test_checker_flags_unused_and_repairs_dropped_steps():
    plan = plan_text('Mix the flour.', ingredients=['flour', 'sugar'])
    found = checker.check(plan, listed=True)
    assert [v.kind for v in found] == ['unused_ingredient'] and "'sugar'" in found[0].message
    plan.sentences[0].actions.clear()
    plan.sentences[0].no_action_reason = ''
    fixed = checker.repair(plan, checker.check(plan, listed=True))
    assert any(v.kind == 'no_action' and v.repaired for v in fixed)
    assert plan.sentences[0].actions[-1].primitive == 'human'


def test_checker_repairs_an_ingredient_a_sentence_names_but_no_step_uses():
    plan = plan_text('Mix the flour. Fold in the sugar gently.', ingredients=['flour', 'sugar'])
    for a in list(plan.sentences[1].actions):       # as if inference had dropped the sugar
        plan.sentences[1].actions.remove(a)
    plan.sentences[1].no_action_reason = 'nothing left to do'
    fixed = checker.repair(plan, checker.check(plan, listed=True))
    assert [(v.kind, v.ingredient, v.repaired) for v in fixed] == [('unused_ingredient', 'sugar', True)]
    assert prims(plan, 1) == ['human'] and 'sugar' in plan.sentences[1].actions[0].args['reason']
    assert not plan.sentences[1].no_action_reason
    assert checker.check(plan, listed=True) == []


# --- variants seen on real web recipes (RISeC train): where a step goes, what the tagger misses ----

def test_verb_after_a_leading_phrase_and_an_abbreviated_unit():
    # "F. In" is not a sentence end for the tagger: "cream" becomes a noun of the previous sentence
    plan = plan_text('Preheat the oven to 375 degrees F. In a large bowl, cream together the butter and sugar.',
                     ingredients=['butter', 'sugar'])
    assert prims(plan, 1) == ['pour', 'pour', 'mix'] and poured(plan, 1) == ['butter', 'sugar']


@pytest.mark.parametrize('sentence,expected', [
    ('Preheat the oven to 350°F and butter a loaf pan.', ['preheat', 'grease']),
    ('Heat oven to 110°C and line two trays with baking paper.', ['preheat', 'grease']),
    ('Butter a round cake tin.', ['grease']),
    ('Brush a large baking sheet with melted butter.', ['grease']),
])
def test_greasing_the_oven_vessel(sentence, expected):
    plan = plan_text(sentence, ingredients=['flour'])
    assert prims(plan, 0) == expected


@pytest.mark.parametrize('sentence', ['Lightly oil the grill grate.', 'Line a pie plate with pastry.'])
def test_greasing_something_else_goes_to_a_person(sentence):
    plan = plan_text('Mix the flour and sugar. ' + sentence, ingredients=['flour', 'sugar'])
    assert prims(plan, 1) == ['human']


def test_covering_the_filled_dish_is_not_greasing():
    plan = plan_text('Mix the flour and sugar. Pour into a baking dish. Cover the dish with foil.',
                     ingredients=['flour', 'sugar'])
    assert prims(plan, 2) == ['human']


def test_moving_food_to_serving_ware_goes_to_a_person():
    plan = plan_text('Mix the flour and sugar. Transfer to plates and serve.', ingredients=['flour', 'sugar'])
    assert prims(plan, 1) == ['human'] and 'scrape' not in prims(plan)


def test_coordinated_operation_the_tagger_misses():
    plan = plan_text('Peel, core and quarter the pears.', ingredients=['pears'])
    assert prims(plan) == ['peel', 'core', 'halve', 'quarter']


def test_all_ingredients_except_one():
    plan = plan_text('Combine all ingredients except the raspberries in a bowl. Fold in the raspberries.',
                     ingredients=['flour', 'sugar', 'milk', 'raspberries'])
    assert poured(plan, 0) == ['flour', 'sugar', 'milk'] and poured(plan, 1) == ['raspberries']


@pytest.mark.parametrize('sentence,primitive', [
    ('Leave to cool for 15 minutes.', 'cool'),
    ('Let the cookies cool for 5 minutes on the sheet.', 'cool'),
    ('Leave to rise for 1 hour.', 'wait'),
])
def test_helper_verbs_take_the_step_they_govern(sentence, primitive):
    plan = plan_text('Mix the flour and water. Pour onto a baking sheet. ' + sentence, ingredients=['flour', 'water'])
    assert prims(plan, 2) == [primitive]


def test_oven_temperature_change_is_a_preheat_not_a_cut():
    plan = plan_text('Mix the flour and water. Pour into a pan. Bake for 10 minutes at 220 C. Reduce the heat to '
                     '180 C and bake for 20 minutes more.', ingredients=['flour', 'water'])
    assert prims(plan, 3) == ['preheat', 'bake'] and plan.sentences[3].actions[0].args['temperature_c'] == 180


def test_shared_head_and_a_name_that_starts_like_a_verb():
    plan = plan_text('Blend olive oil, orange and lemon juice in a jar. Blend in applesauce, and then sour cream.',
                     ingredients=['olive oil', 'orange juice', 'lemon juice', 'applesauce', 'sour cream'])
    assert poured(plan, 0) == ['olive_oil', 'orange_juice', 'lemon_juice']
    assert poured(plan, 1) == ['applesauce', 'sour_cream'] and 'human' not in prims(plan, 1)


def test_vague_duration_is_no_duration():
    plan = plan_text('Mix the flour and water. Chill for several hours.', ingredients=['flour', 'water'])
    acts = plan.sentences[1].actions
    assert [a.primitive for a in acts] == ['refrigerate'] and 'duration_s' not in acts[0].args


def test_a_persons_verb_hands_its_food_to_the_robots_verb():
    plan = plan_text('Melt the butter, and add it to the bowl. Wash the apples and cut them into pieces.',
                     ingredients=['butter', 'apples'])
    assert prims(plan, 0) == ['human', 'pour'] and poured(plan, 0) == ['butter']
    assert prims(plan, 1) == ['human', 'cut']


def test_remove_asks_nothing_unless_a_person_takes_food_out():
    plan = plan_text('Mix the flour and water. Pour into a pan. Bake for 20 minutes. Remove and let stand for '
                     '5 minutes. Remove the cake from the pan.', ingredients=['flour', 'water'])
    assert prims(plan, 3) == ['wait'] and prims(plan, 4) == ['human']


def test_taking_baked_food_out_of_its_molds_is_a_persons_step_even_when_the_oven_is_named():
    plan = plan_text('Mix the flour and water. Pour into the molds. Bake for 20 minutes. Remove the tarts from '
                     'the molds as soon as they come out of the oven. Remove the pan from the oven.',
                     ingredients=['flour', 'water'])
    assert prims(plan, 3) == ['human'] and prims(plan, 4) == []


def test_placing_on_top_of_the_food_in_the_dish_is_a_sprinkle():
    plan = plan_text('Mix the flour and water. Pour into a baking dish. Place the pecans on top.',
                     ingredients=['flour', 'water', 'pecans'])
    assert prims(plan, 2) == ['sprinkle'] and poured(plan, 2) == ['pecans']


def test_the_last_addition_closes_the_mixing_as_in_bakebot_fig4():
    plan = plan_text((__import__('pathlib').Path(__file__).resolve().parents[3] / 'recipes' /
                      'afghan_biscuits.txt').read_text())
    by_sentence = [[a.primitive for a in s.actions] for s in plan.sentences if s.actions]
    assert by_sentence == [['pour', 'mix'], ['pour', 'mix'], ['pour', 'pour'], ['pour', 'mix'], ['scrape'],
                           ['preheat', 'bake']]


def test_an_ingredient_no_sentence_names_goes_to_the_group_reference():
    plan = plan_text('Cream the butter and sugar. Stir in the remaining ingredients.',
                     ingredients=['butter', 'sugar', 'oats'])
    plan.sentences[1].actions.clear()                # as if inference had left the oats out
    plan.sentences[1].no_action_reason = 'nothing left to do'
    fixed = checker.repair(plan, checker.check(plan, listed=True))
    assert [(v.ingredient, v.sentence_index, v.repaired) for v in fixed] == [('oats', 1, True)]
    assert prims(plan, 1) == ['human'] and checker.check(plan, listed=True) == []


def test_a_condition_names_no_ingredient_of_the_mise_en_place():
    plan = plan_text('Soften butter. Add sugar and beat to a cream. Add flour and cocoa.')
    assert 'cream' not in plan.ingredients and 'cream' not in poured(plan)


def test_setting_aside_the_food_a_person_took_out_moves_no_bowl():
    plan = plan_text('Mix the flour and water. Remove the chicken from the pan, and set aside. '
                     'Drain the beans and set aside.', ingredients=['flour', 'water', 'chicken', 'beans'])
    assert prims(plan, 1) == ['human'] and prims(plan, 2) == ['drain']


def test_set_aside_to_soak_for_a_time_is_a_wait():
    plan = plan_text('In a large bowl, combine bread and milk, and set aside to soak for 5 minutes.',
                     ingredients=['bread', 'milk'])
    assert prims(plan, 0) == ['pour', 'pour', 'mix', 'place', 'wait']
    assert plan.sentences[0].actions[-1].args['duration_s'] == 300


@pytest.mark.parametrize('sentence,minutes', [
    ('Take off the foil, and continue to bake for 15 minutes, until the top is golden.', 15),
    ('Bake for 20 minutes, then turn the potatoes, and continue cooking until crisp, about 25 minutes.', 25),
])
def test_continuing_the_bake_is_a_bake_step(sentence, minutes):
    plan = plan_text('Toss the potatoes with the oil. Pour into a baking dish and bake for 20 minutes. ' + sentence,
                     ingredients=['potatoes', 'oil'])
    bakes = [a for a in plan.sentences[2].actions if a.primitive == 'bake']
    assert bakes and bakes[-1].args['duration_s'] == minutes * 60


def test_baking_a_food_still_in_its_own_bowl_moves_it_to_the_dish_first():
    plan = plan_text('Preheat the oven to 200 C. Bake the pastry case for 12 minutes, until pale gold.',
                     ingredients=['pastry case'])
    assert prims(plan, 1) == ['pour', 'scrape', 'bake'] and poured(plan, 1) == ['pastry_case']
    assert plan.sentences[1].actions[-1].args['duration_s'] == 720


def test_the_bowls_contents_over_food_laid_in_the_dish_is_a_scrape():
    plan = plan_text('Arrange the peaches in a buttered baking dish. Rub the butter into the flour and sugar. '
                     'Scatter the topping over the peaches. Bake for 40 minutes.',
                     ingredients=['peaches', 'butter', 'flour', 'sugar'])
    assert prims(plan, 2) == ['scrape'] and prims(plan, 3) == ['bake']


def test_resting_until_cool_is_a_cooling_step():
    plan = plan_text('Simmer the milk and honey for 5 minutes. Remove from the heat and let stand until cool.',
                     ingredients=['milk', 'honey'])
    assert prims(plan, 1)[-1] == 'cool'


@pytest.mark.parametrize('text,expected', [
    ('Boil the potatoes until tender. Drain, cool slightly, and peel.',
     ['drain', 'cool', 'peel']),
    ('Wash the beans and cut into small pieces.', ['human', 'cut']),
])
def test_an_op_without_an_object_acts_on_the_food_just_named(text, expected):
    plan = plan_text(text, ingredients=['potatoes', 'beans', 'salt'])
    last = plan.sentences[-1].actions
    assert [a.primitive for a in last] == expected
    ops = [a for a in last if a.primitive in ('drain', 'peel', 'cut')]
    assert len({a.args['ingredient'] for a in ops}) == 1 and ops[0].args['ingredient'] in ('potatoes', 'beans')


def test_an_op_whose_object_is_no_listed_food_stays_a_persons_step():
    plan = plan_text('Bake the cake for 30 minutes. Cut slits in the top crust.', ingredients=['flour', 'apples'])
    assert all(a.primitive != 'cut' for a in plan.sentences[-1].actions)


@pytest.mark.parametrize('sentence', ['Set the strawberries aside on the cutting board.',
                                      'Put the tomatoes on a chopping board.'])
def test_food_put_on_the_cutting_board_is_a_place_there(sentence):
    plan = plan_text(sentence, ingredients=['strawberries', 'tomatoes', 'sugar'])
    acts = plan.sentences[0].actions
    assert [(a.primitive, a.args['destination']) for a in acts] == [('place', 'cutting_board')]
    assert acts[0].args['object'] in ('strawberries', 'tomatoes')


def test_a_shared_object_belongs_to_the_closer_verb():
    # the parser gives "butter and milk" to both verbs; they are what the potatoes are mashed with
    plan = plan_text('Boil the potatoes. Drain, and mash with butter and milk.',
                     ingredients=['potatoes', 'butter', 'milk'])
    acts = plan.sentences[1].actions
    assert [a.primitive for a in acts] == ['drain', 'human']
    assert acts[0].args['ingredient'] == 'potatoes'


def test_coordinated_op_takes_the_next_verbs_direct_object():
    plan = plan_text('Peel and devein the shrimp.', ingredients=['shrimp', 'garlic'])
    acts = plan.sentences[0].actions
    assert [a.primitive for a in acts] == ['peel', 'human'] and acts[0].args['ingredient'] == 'shrimp'


def test_a_second_cooling_purpose_after_another_verb_is_a_step_of_its_own():
    plan = plan_text('Mix the flour and sugar. Pour into the pan. Bake for 30 minutes. Allow to cool in the pan '
                     'for 10 minutes, then turn out onto a wire rack to cool completely.',
                     ingredients=['flour', 'sugar'])
    assert prims(plan, 3) == ['cool', 'human', 'cool']
    assert plan.sentences[3].actions[0].args['duration_s'] == 600


def test_a_plate_is_serving_ware_and_a_pie_plate_an_oven_vessel():
    plan = plan_text('Grill the chicken. Transfer the chicken to a plate.', ingredients=['chicken', 'salt'])
    assert prims(plan, 1) == ['human']
    plan = plan_text('Mix the flour and sugar. Pour into a pie plate.', ingredients=['flour', 'sugar'])
    assert prims(plan, 1) == ['scrape']


def test_water_to_cover_is_an_amount_not_a_cover_step():
    plan = plan_text('Place the beans in a saucepan with enough water to cover them by one inch.',
                     ingredients=['beans', 'salt'])
    assert prims(plan) == ['pour'] and poured(plan) == ['beans']
