"""Bowls carried across the table leave the others where they are, and draining keeps the food for later.

Both from RISeC batch runs the executive flagged as deviations from the plan: "Boil cabbage leaves 2 minutes;
drain." poured the water into the dish; and a salt bowl carried from over the cookie sheet to the bin, at the
sheet's low pouring height, swept the full mixing bowl 19 cm off its slot (its resting grains left behind), so
the next scrape found the bowl "empty" and skipped."""
import numpy as np
import pytest

from pr2_sim_bridge.primitives import Primitives
from pr2_sim_bridge.world import World


@pytest.fixture(scope='module')
def prims():
    w = World()
    yield Primitives(w)
    w.close()


def test_a_drained_food_stays_in_its_bowl_on_the_table_and_a_drained_liquid_goes_to_the_bin(prims):
    w = prims.w
    r = prims.run('mise_en_place', '', '', {'ingredients': ['beans', 'water', 'sugar'],
                                            'consistency_beans': 'powder', 'consistency_water': 'liquid'})
    assert r.success, r.failure_reason
    n0 = {name: sum(w.contents(name).values()) for name in ('beans', 'water', 'sugar')}
    n_beans, n_water = n0['beans'], n0['water']
    slot = list(w.objects['beans'].geometry['home_xy'])

    r = prims.run('drain', 'beans', '', {})
    assert r.success, r.failure_reason
    assert w.contents('beans') == {'beans': n_beans} and w.objects['beans'].holder == 'table'
    x, y = w.pose('beans')[0][:2]
    assert abs(x - slot[0]) < 0.03 and abs(y - slot[1]) < 0.03           # back on its slot
    assert w.contents('mixing_bowl') == {}
    assert r.data['kept'] == 1.0 and not r.data['liquid']
    for other in ('water', 'sugar'):   # carried back high, not swept across the table from the bin
        x, y = w.pose(other)[0][:2]
        home = w.objects[other].geometry['home_xy']
        assert abs(x - home[0]) < 0.02 and abs(y - home[1]) < 0.02, (other, x, y)
        assert sum(w.contents(other).values()) == n0[other]

    r = prims.run('drain', 'water', '', {})
    assert r.success, r.failure_reason
    assert sum(w.contents('water').values()) <= 0.1 * n_water and r.data['liquid']
    assert w.contents('mixing_bowl') == {}

    # the drained beans are still there to be poured in, as the plan has it
    r = prims.run('pour', 'beans', 'mixing_bowl', {})
    assert r.success, r.failure_reason
    assert w.contents('mixing_bowl').get('beans', 0) >= 0.9 * n_beans

    r = prims.run('drain', 'sugar', 'mixing_bowl', {})
    assert not r.success and 'into the bin' in r.failure_reason


def test_a_bowl_carried_from_the_sheet_to_the_bin_passes_over_the_full_mixing_bowl(prims):
    w = prims.w
    r = prims.run('mise_en_place', '', '', {'ingredients': ['flour', 'salt', 'carrots']})
    assert r.success, r.failure_reason
    for args in (('pour', 'carrots', 'mixing_bowl'), ('scrape', 'mixing_bowl', 'cookie_sheet'),
                 ('pour', 'flour', 'mixing_bowl')):
        r = prims.run(*args, {})
        assert r.success, (args, r.failure_reason)
    n_flour = w.contents('mixing_bowl')['flour']
    r = prims.run('sprinkle', 'salt', 'cookie_sheet', {})
    assert r.success, r.failure_reason
    x, y = w.pose('mixing_bowl')[0][:2]
    home = w.objects['mixing_bowl'].geometry['home_xy']
    assert abs(x - home[0]) < 0.02 and abs(y - home[1]) < 0.02, (x, y)
    assert w.contents('mixing_bowl') == {'flour': n_flour}


def test_resting_grains_follow_a_pushed_bowl_and_spill_from_a_tipped_one(prims):
    import pybullet as p
    w = prims.w
    r = prims.run('mise_en_place', '', '', {'ingredients': ['flour', 'sugar']})
    assert r.success, r.failure_reason
    n = {name: sum(w.contents(name).values()) for name in ('flour', 'sugar')}
    pos, orn = w.pose('flour')
    p.resetBasePositionAndOrientation(w.objects['flour'].body, [pos[0] + 0.08, pos[1], pos[2]], orn,
                                      physicsClientId=w.client)   # pushed along the table
    assert prims.run('wait', '', '', {'duration': 1.0}).success   # any primitive tidies up after itself
    assert sum(w.contents('flour').values()) == n['flour']
    pos, _ = w.pose('sugar')
    p.resetBasePositionAndOrientation(w.objects['sugar'].body, [pos[0], pos[1], pos[2] + 0.05],
                                      p.getQuaternionFromEuler([1.57, 0, 0]), physicsClientId=w.client)  # knocked over
    floating = w.particle_positions('sugar')[1]
    assert w.follow_resting_grains() == ['sugar']            # what the tidying after a primitive does ...
    w.sleep()                                                # ... before the grains rest again
    grains, now = w.particle_positions('sugar')
    assert all(not pt.active for pt in grains)               # spilled, fallen, and resting again
    assert np.linalg.norm(now - floating, axis=1).min() > 0.01   # none left floating where the bowl was
    assert sum(w.contents('flour').values()) == n['flour']


def test_a_bowl_pushed_off_its_place_is_found_where_it_is(prims):
    import pybullet as p
    w = prims.w
    r = prims.run('mise_en_place', '', '', {'ingredients': ['flour', 'sugar']})
    assert r.success, r.failure_reason
    w.objects['mixing_bowl'].perceived_pose = None            # expected at its slot
    pos, orn = w.pose('mixing_bowl')
    moved = [pos[0] + 0.09, pos[1] + 0.05, pos[2]]             # 10 cm: past the 8 cm gate of the layout match
    p.resetBasePositionAndOrientation(w.objects['mixing_bowl'].body, moved, orn, physicsClientId=w.client)
    w.step(60)
    errors = prims.perceive(['mixing_bowl'])
    assert errors['mixing_bowl'] < 0.01, errors
    assert np.linalg.norm(np.array(w.objects['mixing_bowl'].perceived_pose[0][:2]) - moved[:2]) < 0.015
    w.objects['mixing_bowl'].perceived_pose = None
    w.objects['flour'].perceived_pose = None
    errors = prims.perceive(['mixing_bowl', 'flour'])          # beside a bowl that is where it should be
    assert max(errors.values()) < 0.01, errors
