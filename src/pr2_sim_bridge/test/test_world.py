"""The PyBullet kitchen (no ROS): layout, particles, oven door and thermal model."""
import json
import math

import numpy as np
import pybullet as pb
import pytest

from pr2_sim_bridge.world import OvenModel, Particle, World, load_kitchen_config, normalize_name


@pytest.fixture(scope='module')
def world():
    w = World()
    yield w
    w.close()


def test_config_has_the_kitchen():
    cfg = load_kitchen_config()
    for key in ('table', 'counter', 'oven', 'ingredient_grid', 'mixing_bowl', 'cookie_sheet', 'particles'):
        assert key in cfg


def test_normalize_name():
    assert normalize_name('Brown Sugar') == 'brown_sugar'
    assert normalize_name('  cocoa powder ') == 'cocoa_powder'


def test_robot_has_every_pr2_joint(world):
    names = set(world.joint_names)
    assert 'torso_lift_joint' in names and 'head_tilt_joint' in names
    for arm in 'rl':
        assert set(world.arm_joint_names(arm)) <= names
    snap_names, pos, vel, _ = world.joint_snapshot()
    assert set(snap_names) == names and len(pos) == len(vel) == len(names)
    assert 'package://' not in world.robot_description and 'file://' in world.robot_description


def test_fixed_objects_and_grid(world):
    for name in ('mixing_bowl', 'cookie_sheet', 'oven', 'cutting_board', 'knife', 'spatula'):
        assert name in world.objects
    a, b = world.grid_slot(0), world.grid_slot(1)
    assert a != b
    with pytest.raises(ValueError):
        world.grid_slot(1000)


def test_particles_stay_in_their_bowl_and_sleep_wake_is_lossless(world):
    world.reset()
    world.add_ingredient_bowl('flour', 0)
    world.add_ingredient_bowl('sugar', 1)
    n = world.cfg['particles']['per_bowl']
    assert world.contents('flour') == {'flour': n}
    assert world.wake('flour') == n
    world.step(int(0.5 / world.dt))
    assert world.contents('flour') == {'flour': n}
    assert world.sleep() == n          # only flour was awake
    assert world.contents('sugar') == {'sugar': n}
    assert world.contents('mixing_bowl') == {}


def test_door_hinge_and_handle(world):
    world.reset()
    assert world.door_angle() == pytest.approx(0.0, abs=1e-6)
    h0 = world.handle_position()
    pb.resetJointState(world.oven_body, 0, 1.0, physicsClientId=world.client)
    h1 = world.handle_position()
    # opening swings the handle towards the robot (-x) and down
    assert h1[0] < h0[0] - 0.1 and h1[2] < h0[2] - 0.05
    pb.resetJointState(world.oven_body, 0, 0.0, physicsClientId=world.client)


def test_oven_model_heats_and_loses_heat_with_the_door_open():
    closed, opened = OvenModel(), OvenModel()
    closed.setpoint_c = opened.setpoint_c = 180.0
    closed.step(300.0, door_open=False)
    opened.step(300.0, door_open=True)
    assert 120.0 < closed.temperature_c < 185.0
    assert opened.temperature_c < closed.temperature_c
    closed.step(3000.0, door_open=False)      # the thermostat holds the setpoint
    assert abs(closed.temperature_c - 180.0) < 5.0
    assert OvenModel().steady_state_c() > 300.0


def test_advance_clock_does_not_step_physics(world):
    world.reset()
    steps = world.physics_steps
    world.oven.setpoint_c = 200.0
    world.advance_clock(120.0)
    assert world.physics_steps == steps and world.sim_time == pytest.approx(120.0)
    assert world.oven.temperature_c > 60.0
    with pytest.raises(ValueError):
        world.advance_clock(-1.0)


def test_state_is_json(world):
    st = world.state()
    text = json.dumps(st)
    assert 'oven' in text and st['oven']['door_angle_rad'] == pytest.approx(0.0, abs=1e-3)
    names = {o['name'] for o in st['objects']}
    assert {'mixing_bowl', 'cookie_sheet', 'oven'} <= names


def test_state_lists_the_bowls_waiting_off_the_table(world):
    world.reset()
    world.add_ingredient_bowl('flour', 0)
    world.pantry = [('raisins', 'powder'), ('oats', 'powder')]
    try:
        objs = {o['name']: o for o in world.state()['objects']}
        far_edge = world.cfg['table']['center_xy'][0] + world.cfg['table']['size_m'][0] / 2
        for name in ('raisins', 'oats'):
            o = objs[name]
            assert o['kind'] == 'ingredient_bowl' and o['holder'] == 'pantry' and o['contents'] == [name]
            assert o['position'][0] > far_edge and o['particle_count'] == world.cfg['particles']['per_bowl']
        assert objs['raisins']['position'][1] != objs['oats']['position'][1]   # side by side, not stacked
        assert objs['flour']['holder'] == 'table'
        json.dumps(world.state())
    finally:
        world.pantry = []
    assert 'raisins' not in {o['name'] for o in world.state()['objects']}


def test_split_solid_cuts_a_piece(world):
    world.reset()
    obj = world.add_solid_ingredient('apple')
    x = world.pose('apple')[0][0]
    assert world.split_solid('apple', x) == 1
    assert len(obj.geometry['pieces']) == 2
    assert world.split_solid('apple', x + 1.0) == 0
    assert math.isfinite(float(np.sum(world.pose('apple')[0])))


def test_the_sheet_weighs_its_resting_dough():
    """Dormant grains have no body: the sheet takes their weight, so a gripper closing on its lip or a bowl
    set down beside it does not push a sheet that is lighter than it is."""
    w = World()
    try:
        (sx, sy, sz), _ = w.pose('cookie_sheet')
        for i in range(10):
            pt = Particle('dough', (0.8, 0.7, 0.5, 1.0), -1, False)
            w._make_dynamic(pt, (sx - 0.05 + 0.02 * (i % 5), sy - 0.02 + 0.04 * (i // 5), sz + 0.03))
            w.particles.append(pt)
        w.step(120)

        def mass():
            return pb.getDynamicsInfo(w.objects['cookie_sheet'].body, -1, physicsClientId=w.client)[0]
        sheet = float(w.cfg['cookie_sheet']['mass_kg'])
        assert mass() == pytest.approx(sheet)
        assert w.sleep('cookie_sheet') == 10
        assert mass() == pytest.approx(sheet + 10 * float(w.cfg['particles']['mass_kg']))
        w.wake('cookie_sheet')
        assert mass() == pytest.approx(sheet)
    finally:
        w.close()
