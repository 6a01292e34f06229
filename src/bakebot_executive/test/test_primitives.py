"""Baking primitives: plan-level rules (kitchen.py's), world predicates, motion planning and replanning."""
import math

import pytest

from bakebot_executive.machine import assemble, effects, precondition
from bakebot_executive.primitives import (Defaults, MotionPrimitive, ObjectView, Param, PlanContext, Strips,
                                          WorldView, make_baking_primitive, mise_en_place, next_orientation,
                                          norm_name, plan_motions, retry_context, search, world_facts)


def world(**objs):
    """A world with the given objects (name -> (contents, particles))."""
    o = {n: ObjectView(n, 'bowl', tuple(c), p, 'table') for n, (c, p) in objs.items()}
    return WorldView(objects=o)


def test_norm_name():
    assert norm_name('Brown Sugar') == 'brown_sugar'
    assert norm_name('  cocoa-powder ') == 'cocoa_powder'


def _steps(*actions):
    """The assembled steps of one sentence's actions [(primitive, args)], mise en place first."""
    plan = assemble({'sentences': [{'index': 0, 'text': 'x', 'actions': [
        {'primitive': p, 'args': a} for p, a in actions]}]})
    return plan, {s.primitive if s.primitive != 'pour' else f"pour {s.args['ingredient']}": s for s in plan.steps}


def test_pour_follows_the_kitchen_rules():
    plan, st = _steps(('pour', {'ingredient': 'Butter'}))
    state = plan.initial_state
    assert precondition(st['pour Butter'], state) == ''
    after = effects(st['pour Butter'], state)
    assert after.bowl == ('butter',) and 'butter' not in after.unused
    assert 'already used' in precondition(st['pour Butter'], after)  # an ingredient is poured once


def test_mix_needs_a_nonempty_bowl_and_bake_a_full_sheet():
    plan, st = _steps(('pour', {'ingredient': 'butter'}), ('mix', {}), ('scrape', {}), ('bake', {}))
    state = plan.initial_state
    assert precondition(st['mix'], state) == 'the mixing bowl is empty'
    assert precondition(st['bake'], state).startswith('nothing on the cookie sheet')
    state = effects(st['scrape'], effects(st['pour butter'], state))
    assert precondition(st['bake'], state) == ''
    assert precondition(st['mix'], state) == 'the mixing bowl is empty'   # scraped out
    assert effects(st['mix'], state) == state                              # not applicable: no change


def test_steps_the_kitchen_does_not_model_have_no_rule():
    plan, st = _steps(('preheat', {}), ('wait', {}), ('frobnicate', {}))
    state = plan.initial_state
    assert all(precondition(s, state) == '' and effects(s, state) == state for s in plan.steps)


def test_world_facts_from_world_state():
    w = WorldView(objects={'mixing_bowl': ObjectView('mixing_bowl', 'mixing_bowl', ('butter',), 5, 'table'),
                           'cookie_sheet': ObjectView('cookie_sheet', 'cookie_sheet', (), 0, 'table')},
                  oven_setpoint_c=180.0, oven_contents=('cookie_sheet',))
    f = world_facts(w)
    assert ('contains', 'mixing_bowl', 'butter') in f
    assert ('nonempty', 'mixing_bowl') in f and ('nonempty', 'cookie_sheet') not in f
    assert ('oven_at', '180') in f and ('at', 'cookie_sheet', 'oven') in f
    assert ('transferred', 'mixing_bowl', 'cookie_sheet') not in f


def test_pour_plan_uses_first_orientation_and_next_on_retry():
    bp = make_baking_primitive('pour', {'ingredient': 'sugar'}, [Param.number('pouring_angle_max', 0.5, 'rad', 'akg')])
    w = world(sugar=(['sugar'], 10), mixing_bowl=([], 0))
    ctx = PlanContext()
    plan = plan_motions(bp, w, ctx)
    assert [m.primitive for m in plan.motions] == ['pour']
    m = plan.motions[0]
    assert (m.target, m.destination) == ('sugar', 'mixing_bowl')
    assert m.param('grasp_orientation').value == '12'
    assert m.param('pouring_angle_max').numeric == 0.5 and m.param('pouring_angle_max').source == 'akg'
    assert m.param('pouring_duration').source == 'default'
    ctx2 = retry_context(ctx, m)
    assert plan_motions(bp, w, ctx2).motions[0].param('grasp_orientation').value == '3'
    ctx3 = retry_context(ctx2, plan_motions(bp, w, ctx2).motions[0])
    assert plan_motions(bp, w, ctx3).motions[0].param('grasp_orientation').value == '6'


def test_akg_tilts_past_horizontal_are_clamped_for_a_pour_and_dropped_for_a_sprinkle():
    # the AKG's powder profile (45..100 deg) and sprinkling profile (100..135 deg): the bridge stops at pi/2
    powder = [Param.number('pouring_angle_min', 0.7854, 'rad', 'akg'), Param.number('pouring_angle_max', 1.7453, 'rad', 'akg')]
    w = world(flour=(['flour'], 10), mixing_bowl=([], 0), cookie_sheet=([], 0))
    m = plan_motions(make_baking_primitive('pour', {'ingredient': 'flour'}, powder), w, PlanContext()).motions[0]
    assert m.param('pouring_angle_max').numeric == pytest.approx(math.pi / 2)
    assert 'clamped from 1.7453' in m.param('pouring_angle_max').source
    assert m.param('pouring_angle_min').numeric == 0.7854 and m.param('pouring_angle_min').source == 'akg'
    shaken = [Param.number('pouring_angle_min', 1.7453, 'rad', 'akg'), Param.number('pouring_angle_max', 2.3562, 'rad', 'akg')]
    s = plan_motions(make_baking_primitive('sprinkle', {'ingredient': 'flour', 'destination': 'cookie_sheet'}, shaken),
                     w, PlanContext()).motions[0]
    assert s.param('pouring_angle_max') is None and s.param('pouring_angle_min') is None


def test_next_orientation_cycles_when_all_failed():
    assert next_orientation(['12', '3'], ['12', '3'], 3) == '3'
    assert next_orientation(['12', '3', '6', '9'], ['12'], 1) == '3'


def test_pour_goal_already_in_world_means_no_motion():
    bp = make_baking_primitive('pour', {'ingredient': 'sugar'})
    w = world(sugar=([], 0), mixing_bowl=(['sugar'], 10))
    plan = plan_motions(bp, w)
    assert plan.found and plan.motions == ()
    assert 'already holds' in plan.note


def test_pour_after_simulator_reset_restocks_unused_ingredients_first():
    bp = make_baking_primitive('pour', {'ingredient': 'flour'})
    w = world(mixing_bowl=([], 0))  # bowls gone: the bridge restarted
    plan = plan_motions(bp, w, PlanContext(unused_ingredients=('flour', 'cocoa')))
    assert [m.primitive for m in plan.motions] == ['mise_en_place', 'pour']
    assert [p.value for p in plan.motions[0].parameters if p.name == 'ingredient'] == ['flour', 'cocoa']


def test_bake_inserts_preheat_when_the_oven_is_cold():
    bp = make_baking_primitive('bake', {'duration_s': 900.0, 'temperature_c': 180.0})
    plan = plan_motions(bp, world(cookie_sheet=(['dough'], 5)))
    assert [m.primitive for m in plan.motions] == ['preheat', 'bake']
    assert plan.motions[0].param('temperature_c').numeric == 180.0
    bake = plan.motions[1]
    assert (bake.target, bake.destination) == ('cookie_sheet', 'oven')
    assert bake.param('duration').numeric == 900.0 and bake.param('duration').unit == 's'
    hot = WorldView(objects={}, oven_setpoint_c=180.0)
    assert [m.primitive for m in plan_motions(bp, hot).motions] == ['bake']


def test_bake_without_temperature_uses_the_oven_setpoint():
    bp = make_baking_primitive('bake', {})
    plan = plan_motions(bp, WorldView(oven_setpoint_c=175.0))
    assert [m.primitive for m in plan.motions] == ['bake']
    assert plan.motions[0].param('temperature_c').numeric == 175.0
    assert plan.motions[0].param('duration').source == 'default'


def test_preheat_already_at_temperature_is_skipped():
    bp = make_baking_primitive('preheat', {'temperature_c': 180.0})
    assert plan_motions(bp, WorldView(oven_setpoint_c=180.0)).motions == ()
    assert plan_motions(bp, WorldView(oven_setpoint_c=150.0)).motions[0].primitive == 'preheat'


def test_mix_retry_tightens_the_circle_within_the_akg_bound():
    bp = make_baking_primitive('mix', {}, [Param.number('radius_fraction_max', 0.7, '1', 'akg:Stirring')])
    r0 = plan_motions(bp, WorldView()).motions[0].param('radius_fraction_max')
    r1 = plan_motions(bp, WorldView(), PlanContext(attempt=1, tighter=1)).motions[0].param('radius_fraction_max')
    assert r0.numeric == 0.7 and r0.source == 'akg:Stirring'
    assert r1.numeric == pytest.approx(0.56) and 'retry1' in r1.source


def test_mix_that_only_did_not_mix_is_retried_on_the_same_circle():
    """A tighter circle sweeps fewer grains (at 0.45 of the radius 6-18% moved and the index fell): only a
    mix that spilled, left the bowl or failed otherwise is retried tighter; 'not mixed' stirs on the same."""
    bp = make_baking_primitive('mix', {}, [Param.number('radius_fraction_max', 0.7, '1', 'akg:Stirring')])
    m = plan_motions(bp, WorldView()).motions[0]
    not_mixed = retry_context(retry_context(PlanContext(), m, 'not mixed: circular x20; mixing index 0.60 -> 0.80'),
                              m, 'not mixed: circular x20; mixing index 0.78 -> 0.83')
    r = plan_motions(bp, WorldView(), not_mixed).motions[0].param('radius_fraction_max')
    assert not_mixed.attempt == 2 and r.numeric == 0.7 and r.source == 'akg:Stirring'
    spilled = retry_context(PlanContext(), m, 'spilled while mixing: circular x20')
    assert plan_motions(bp, WorldView(), spilled).motions[0].param('radius_fraction_max').numeric == \
        pytest.approx(0.56)
    assert retry_context(PlanContext(), None).tighter == 1          # no world state / no plan: as before


def test_scrape_goal_is_read_from_the_world():
    bp = make_baking_primitive('scrape', {})
    full = world(mixing_bowl=(['butter'], 5), cookie_sheet=([], 0))
    assert plan_motions(bp, full).motions[0].describe() == 'scrape(mixing_bowl -> cookie_sheet)'
    done = world(mixing_bowl=([], 0), cookie_sheet=(['butter'], 5))
    assert plan_motions(bp, done).motions == ()


def test_missing_bowl_never_resets_a_kitchen_in_progress():
    bp = make_baking_primitive('pour', {'ingredient': 'flour'})
    w = world(mixing_bowl=(['butter'], 10), sugar=(['sugar'], 10))  # flour's bowl missing, butter poured
    plan = plan_motions(bp, w, PlanContext(unused_ingredients=('flour',)))
    assert not plan.found and 'present(flour)' in plan.note


def test_cut_family_gets_default_tool_and_position():
    bp = make_baking_primitive('dice', {'ingredient': 'onion'})
    m = plan_motions(bp, world(onion=(['onion'], 1))).motions[0]
    assert m.primitive == 'dice' and m.target == 'onion'
    assert m.param('tool').value == 'knife' and m.param('position').source == 'default'


def test_wait_and_cool_carry_duration():
    m = plan_motions(make_baking_primitive('cool', {'duration_s': 120}), WorldView()).motions[0]
    assert m.param('duration').numeric == 120.0 and m.param('duration').source == 'recipe'


def test_search_returns_none_when_unreachable():
    from bakebot_executive.primitives import MotionOp
    ops = [MotionOp(MotionPrimitive('x'), Strips(pre=frozenset({('never',)}), add=frozenset({('g',)})))]
    assert search(frozenset(), ops, frozenset({('g',)})) is None
    assert search(frozenset({('g',)}), ops, frozenset({('g',)})) == []


def test_mise_en_place_deduplicates_and_drops_fixed_objects():
    m = mise_en_place(['Butter', 'butter', 'mixing_bowl', 'Brown Sugar'], {'butter': 'solid'})
    assert m.primitive == 'mise_en_place'
    assert [(p.name, p.value) for p in m.parameters] == [
        ('ingredient', 'butter'), ('ingredient_butter', 'butter'), ('consistency_butter', 'solid'),
        ('ingredient', 'brown_sugar'), ('ingredient_brown_sugar', 'brown_sugar')]
    by_name = {p.name: p.value for p in m.parameters}  # what a dict-based reader keeps
    assert {v for k, v in by_name.items() if k.startswith('ingredient')} == {'butter', 'brown_sugar'}


def test_defaults_are_configurable():
    d = Defaults(grasp_orientations=('9', '6'), mix_repetitions=3)
    bp = make_baking_primitive('pour', {'ingredient': 'a'})
    assert plan_motions(bp, world(a=(['a'], 1)), PlanContext(defaults=d)).motions[0].param(
        'grasp_orientation').value == '9'
    mix = plan_motions(make_baking_primitive('mix', {}), WorldView(), PlanContext(defaults=d)).motions[0]
    assert mix.param('repetitions').numeric == 3
