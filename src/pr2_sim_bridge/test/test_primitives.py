"""Baking primitives in the world (no ROS): bad input, oven, a real pour, checked in the world."""
import math

import numpy as np
import pybullet as p
import pytest

from pr2_sim_bridge.primitives import CANCELED, FAILED, SUPPORTED, UNSUPPORTED, Primitives
from pr2_sim_bridge.world import World


@pytest.fixture(scope='module')
def prims():
    w = World()
    primitives = Primitives(w)
    yield primitives
    w.close()


def test_unsupported_and_bad_input_fail_with_reasons(prims):
    r = prims.run('juggle', 'egg')
    assert r.outcome == UNSUPPORTED and r.failure_reason == "unsupported primitive 'juggle'"
    r = prims.run('pour', 'unicorn_milk', 'mixing_bowl')
    assert r.outcome == FAILED and "no object 'unicorn_milk'" in r.failure_reason
    r = prims.run('preheat', 'oven', '', {'temperature_c': 900})
    assert not r.success and 'outside' in r.failure_reason
    r = prims.run('preheat', 'oven', '', {'temperature_c': 'hot'})
    assert not r.success and 'not a number' in r.failure_reason
    r = prims.run('mix', 'mixing_bowl', '', {'radius_fraction_max': 2.0})
    assert not r.success
    r = prims.run('mise_en_place', '', '', {})
    assert not r.success and 'ingredient' in r.failure_reason
    r = prims.run('bake', 'cookie_sheet', 'oven', {'duration': -5})
    assert not r.success and 'duration' in r.failure_reason
    assert 'pour' in SUPPORTED and 'bake' in SUPPORTED


def test_preheat_reaches_the_temperature_and_wait_advances_the_clock(prims):
    w = prims.w
    t0 = w.sim_time
    r = prims.run('preheat', 'oven', '', {'temperature_c': 180.0})
    assert r.success, r.failure_reason
    assert w.oven.temperature_c >= 180.0 - w.cfg['oven']['preheat_tolerance_c']
    assert 200.0 < w.sim_time - t0 < 900.0          # a real warm-up, not instant
    steps = w.physics_steps
    r = prims.run('wait', '', '', {'duration': 600.0})
    assert r.success and r.sim_duration_s == pytest.approx(600.0, abs=1.0)
    assert w.physics_steps == steps                  # nothing moved: the clock advanced
    assert abs(w.oven.temperature_c - 180.0) < 5.0   # the thermostat holds it


def test_preheat_shuts_a_door_left_open_before_it_heats(prims):
    # a bake that failed after opening the door left it open; the oven then never reached its setpoint
    w = prims.w
    prims.open_door('oven')
    assert w.door_angle('oven') >= w.cfg['oven']['door_open_min_rad']
    r = prims.run('preheat', 'oven', '', {'temperature_c': 200.0})
    assert r.success, r.failure_reason
    assert w.door_angle('oven') <= w.cfg['oven']['door_closed_max_rad']
    assert w.oven.temperature_c >= 200.0 - w.cfg['oven']['preheat_tolerance_c']


def test_mise_en_place_then_pour_moves_the_particles(prims):
    fb = []
    r = prims.run('mise_en_place', '', '', {'ingredient': 'butter', 'ingredient_2': 'Brown Sugar'},
                  feedback=lambda i, n, m, d: fb.append(m))
    assert r.success, r.failure_reason
    assert {'butter', 'brown_sugar'} <= set(prims.w.objects)
    assert max(r.data['perception_error_m'].values()) <= 0.01
    assert fb == ['reset_kitchen', 'lay_out_bowls', 'perceive_table']
    n0 = sum(prims.w.contents('butter').values())
    steps = []
    r = prims.run('pour', 'butter', 'mixing_bowl', {'pouring_angle_max': math.radians(45)},
                  feedback=lambda i, n, m, d: steps.append(m))
    assert r.success, r.failure_reason
    assert prims.w.contents('mixing_bowl').get('butter', 0) >= 0.9 * n0   # checked in the world
    assert prims.w.contents('butter') == {}
    assert steps[0] == 'perceive' and any(s.startswith('grasp_rim_') for s in steps) and 'pour' in steps
    assert r.data['grasp'] in ('12', '3', '6', '9')
    # the emptied bowl lies still in the bin (a static body): nothing rattles there, so the world is quiet
    # and the robot's next motions need no physics steps
    assert prims.w.objects['butter'].holder == 'discard_bin'
    assert p.getDynamicsInfo(prims.w.objects['butter'].body, -1, physicsClientId=prims.w.client)[0] == 0.0
    assert prims.w.quiet()
    prims.w.physics_everywhere = True        # pr2-bench rtf --baseline: no motion is taken kinematically
    assert not prims.w.quiet()
    prims.w.physics_everywhere = False
    # the bowl is empty now: a second pour is refused with a reason
    r = prims.run('pour', 'butter', 'mixing_bowl')
    assert not r.success and ('empty' in r.failure_reason or 'not on the table' in r.failure_reason)


def test_cancel_stops_a_primitive(prims):
    calls = {'n': 0}

    def canceled():
        calls['n'] += 1
        return calls['n'] > 3
    r = prims.run('pour', 'brown_sugar', 'mixing_bowl', canceled=canceled)
    assert r.outcome == CANCELED and r.failure_reason == 'canceled'
    assert prims.w.held('r') is None and prims.w.held('l') is None


def test_halve_cuts_the_solid_in_the_world(prims):
    r = prims.run('mise_en_place', '', '', {'ingredients': ['apple'], 'consistency_apple': 'solid'})
    assert r.success, r.failure_reason
    r = prims.run('halve', 'apple', '', {'repetitions': 1, 'position': 'halving_position', 'tool': 'knife'})
    assert r.success, r.failure_reason
    assert len(prims.w.objects['apple'].geometry['pieces']) == 2
    assert prims.w.objects['knife'].holder == 'stand'      # put back
    r = prims.run('slice', 'apple', '', {'tool': 'spoon'})
    assert not r.success and 'spoon' in r.failure_reason


def test_every_solid_is_placed_and_cut_where_it_lies(prims):
    solids = {'ingredients': ['apple', 'pear', 'carrot'], 'consistency_apple': 'solid',
              'consistency_pear': 'solid', 'consistency_carrot': 'solid'}
    r = prims.run('mise_en_place', '', '', solids)
    assert r.success, r.failure_reason
    ys = sorted(prims.w.pose(n)[0][1] for n in ('apple', 'pear', 'carrot'))
    assert min(np.diff(ys)) > 0.07                          # side by side, not on top of each other
    assert all(prims.w.objects[n].holder == 'cutting_board' for n in ('apple', 'pear', 'carrot'))
    r = prims.run('halve', 'pear', '', {'repetitions': 1})
    assert r.success, r.failure_reason
    assert len(prims.w.objects['pear'].geometry['pieces']) == 2
    assert len(prims.w.objects['apple'].geometry['pieces']) == 1   # its neighbour is untouched
    too_many = dict(solids, ingredients=solids['ingredients'] + ['leek'], consistency_leek='solid')
    r = prims.run('mise_en_place', '', '', too_many)
    assert not r.success and 'cutting board' in r.failure_reason


def test_mix_measures_the_index_and_cool_and_refrigerate_move_the_sheet(prims):
    w = prims.w
    r = prims.run('mise_en_place', '', '', {'ingredients': ['butter', 'sugar']})
    assert r.success, r.failure_reason
    for ing in ('butter', 'sugar'):
        assert prims.run('pour', ing, 'mixing_bowl').success
    r = prims.run('mix', 'mixing_bowl', '', {'repetitions': 2})
    before, after = r.data['mixing_index_before'], r.data['mixing_index_after']
    assert 0.0 <= before <= 1.0 and 0.0 <= after <= 1.0
    threshold = w.cfg['mixing']['threshold']
    assert r.data['mixing_threshold'] == threshold
    assert r.success == (after >= threshold)
    assert (w.objects['mixing_bowl'].state == 'mixed') == (after >= threshold)
    assert w.mixing_index('mixing_bowl').value == pytest.approx(after, abs=0.05)
    # the spatula's tip went round once each way per round, measured in the world (one-way circles swirl
    # the bowl round as one body); a round short of the threshold is done again
    rounds = 1 + r.data.get('extra_rounds', 0)
    assert r.data['turns_anticlockwise'] == pytest.approx(rounds, abs=0.15 * rounds), r.detail
    assert r.data['turns_clockwise'] == pytest.approx(rounds, abs=0.15 * rounds), r.detail
    # the sheet: onto the rack, time passes, back; into the fridge behind its door, back
    t0 = w.sim_time
    r = prims.run('cool', 'cookie_sheet', '', {'duration': 300})
    assert r.success, r.failure_reason
    assert r.data['placed_on'] == 'cooling_rack' and w.sim_time - t0 >= 300
    assert w.objects['cookie_sheet'].holder == 'table'
    t0 = w.sim_time
    r = prims.run('refrigerate', 'cookie_sheet', '', {'duration': 900})
    assert r.success, r.failure_reason
    assert r.data['placed_on'] == 'fridge' and w.sim_time - t0 >= 900
    assert w.objects['cookie_sheet'].state == 'chilled'
    assert w.door_angle('fridge') <= w.cfg['fridge']['door_closed_max_rad']
    assert w.objects['cookie_sheet'].holder == 'table'
    # carried to the fridge and back past the oven along the aisle: the oven's door was not pushed in
    assert abs(w.door_angle('oven')) < 0.02


def test_the_akgs_orbital_mix_stirs_out_to_the_wall_and_mixes_two_pours(prims):
    """The mix of "Add the sugar and the butter and mix." as the graph sends it (AKG: orbital, 10 repetitions,
    0.7 of the radius; the pours with the AKG's angle). The second pour pushes the first out to the wall, so
    a blade whose outer edge ran at 0.7 of the radius never reached half the floor: 0.57 -> 0.75 in five
    rounds, and the same after each of the executive's three tries (issue 13's chaos test)."""
    w = prims.w
    assert prims.run('mise_en_place', '', '', {'ingredients': ['sugar', 'butter']}).success
    for ing in ('sugar', 'butter'):
        r = prims.run('pour', ing, 'mixing_bowl', {'pouring_angle_max': 1.5, 'pouring_duration': 3.0,
                                                    'grasp_orientation': '12'})
        assert r.success, r.failure_reason
    r = prims.run('mix', 'mixing_bowl', '', {'motion': 'orbital', 'repetitions': 10.0, 'radius_fraction_max': 0.7})
    g, blade = w.objects['mixing_bowl'].geometry, w.objects['spatula'].geometry['blade'][0]
    # the blade's centre on 0.7 of the radius: its outer edge within a grain of the wall
    assert r.data['path_radius_m'] == pytest.approx(0.7 * g['inner_radius'])
    assert g['inner_radius'] - (r.data['path_radius_m'] + blade / 2) < 2 * w.cfg['particles']['radius_m']
    assert r.success, r.detail or r.failure_reason
    assert r.data['mixing_index_before'] < 0.75 < w.cfg['mixing']['threshold'] <= r.data['mixing_index_after']
    assert r.data['moved_fraction'] > 0.9 and r.data['containment'] == 1.0, r.detail


def test_a_mix_that_did_not_mix_leaves_the_grains_as_they_were(prims):
    """Only a mix that passed turns what is in the bowl into (sticky) batter. A failed one used to as well,
    so the executive's retry stirred sticky sugar where the failed mix had left it (issue 13's failing run:
    0.56 -> 0.83 in three tries, the grains moved fewer at each try)."""
    w = prims.w
    mc = w.cfg['mixing']
    saved = dict(mc)
    try:
        assert prims.run('mise_en_place', '', '', {'ingredients': ['butter', 'sugar']}).success
        for ing in ('butter', 'sugar'):
            assert prims.run('pour', ing, 'mixing_bowl').success
        mc.update(threshold=1.01, max_extra_rounds=0)                   # the index is at most 1: cannot pass
        r = prims.run('mix', 'mixing_bowl', '', {'repetitions': 1})
        assert not r.success and r.failure_reason.startswith('not mixed'), r.failure_reason
        in_bowl = [pt for pt, m in zip(*_in_bowl(w)) if m]
        assert len(in_bowl) == 80 and {pt.state for pt in in_bowl} == {'raw'}
        assert w.objects['mixing_bowl'].state != 'mixed'
        mc.update(threshold=0.0)                                        # any index passes
        assert prims.run('mix', 'mixing_bowl', '', {'repetitions': 1}).success
        assert {pt.state for pt, m in zip(*_in_bowl(w)) if m} == {'mixed'}
        assert w.objects['mixing_bowl'].state == 'mixed'
    finally:
        mc.clear()
        mc.update(saved)


def _in_bowl(w):
    sel, pts = w.particle_positions()
    return sel, w.inside_bowl('mixing_bowl', pts)


def test_more_bowls_than_slots_wait_and_are_swapped_in_when_every_slot_is_full(prims):
    w = prims.w
    names = ['flour', 'sugar', 'cocoa', 'salt', 'oats', 'coconut', 'raisins']     # 7 bowls, 6 slots
    r = prims.run('mise_en_place', '', '', {f'ingredient_{i}': n for i, n in enumerate(names)})
    assert r.success, r.failure_reason
    assert r.data['waiting'] == ['raisins'] and 'raisins' not in w.objects
    grains = len(w.particles)
    # every slot holds a full bowl: the one set out longest ago (flour, slot 0) goes back to wait, full
    r = prims.run('pour', 'raisins', 'mixing_bowl')
    assert r.success, r.failure_reason
    assert 'flour' not in w.objects and [i for i, _ in w.pantry] == ['flour']
    assert w.contents('mixing_bowl').get('raisins', 0) >= 0.9 * prims.initial_counts['raisins'] > 0
    assert not any(pt.ingredient == 'flour' for pt in w.particles)         # its grains went with it
    assert len(w.particles) == grains + prims.initial_counts['raisins'] - prims.initial_counts['flour']
    r = prims.run('pour', 'flour', 'mixing_bowl')       # set out again, full, where the raisins stood
    assert r.success, r.failure_reason
    assert w.pantry == []
    assert w.contents('mixing_bowl').get('flour', 0) >= 0.9 * prims.initial_counts['flour'] > 0


def test_a_held_bowl_that_touches_nothing_is_carried_without_physics_until_it_touches_the_table():
    """Kinematic carrying: with no grain active and nothing else moving, what the gripper holds follows it
    exactly, and no physics step is taken; the moment it touches something the physics takes over."""
    w = World()
    try:
        prims = Primitives(w)
        assert prims.run('mise_en_place', '', '', {'ingredients': ['sugar']}).success
        prims.perceive(['sugar'])
        prims.grasp_bowl('r', 'sugar', '6')
        tp, tq = w.tool_pose('r')
        assert prims.m.move_cartesian('r', tp + [0, 0, 0.08], tq).ok    # off the table: physics-stepped
        assert not w.held_in_contact() and w.quiet(carrying=True) and not w.quiet()

        def bowl_in_wrist():
            link = w.link_index['r_wrist_roll_link']
            ls = p.getLinkState(w.robot, link, computeForwardKinematics=True, physicsClientId=w.client)
            pos, orn = w.pose('sugar')
            return np.array(p.multiplyTransforms(*p.invertTransform(ls[0], ls[1]), pos.tolist(), orn.tolist())[0])
        steps0, t0, rel0 = w.physics_steps, w.sim_time, bowl_in_wrist()
        (x0, y0), h0 = w.base_xy, prims.m.torso()
        assert prims.m.drive_base(x0 - 0.1, y0 - 0.05).ok
        prims.m.set_torso(h0 + 0.05)
        assert w.physics_steps == steps0 and w.sim_time > t0 + 0.5        # time passed, no physics step
        assert np.linalg.norm(bowl_in_wrist() - w.rigid_grasps['r'][1]) < 1e-6   # held exactly as grasped
        assert np.linalg.norm(bowl_in_wrist() - rel0) < 0.001             # (physics had it sag 0.1 mm)
        assert sum(w.contents('sugar').values()) == 40                    # its grains rode along
        # the torso down, the bowl onto the table: kinematic until it touches, then physics-stepped
        top = w.cfg['table']['height_m']
        prims.m.set_torso(prims.m.torso() - (w.aabb('sugar')[0][2] - top) - 0.005)
        assert w.physics_steps > steps0                                   # (all kinematic, it would sink in)
    finally:
        w.close()
