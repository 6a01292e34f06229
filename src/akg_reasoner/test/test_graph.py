"""The AKG content: cores, groups, verbs, parameters (paper's Tables 1, 3 and 4), food knowledge."""
import math

import pytest

from akg_reasoner.config import load_config
from akg_reasoner.evaluate import load_labelled
from akg_reasoner.reasoner import ReasonerConfig

CORES = {'Cutting', 'Pouring', 'Mixing', 'Pick and place', 'Cook and cool', 'Preparing'}

from akg_reasoner.paper_tables import TABLE1, TABLE4, check  # noqa: E402


def test_six_cores_and_groups(reasoner):
    idx = reasoner.index
    assert set(idx.cores.values()) == CORES
    for core in CORES:
        assert any(g.core_label == core for g in idx.groups.values()), core
    labels = {g.label for g in idx.groups.values()}
    for needed in ('Cutting', 'Slicing', 'Dicing', 'Julienning', 'Halving', 'Quartering', 'Pouring', 'Draining',
                   'Sprinkling', 'Cascading', 'Flowing', 'Splashing', 'Streaming', 'Pouring through', 'Spilling',
                   'Mixing', 'Stirring', 'Whisking', 'Beating', 'Folding', 'Adding', 'Blending', 'Pick and place',
                   'Picking', 'Placing', 'Heating', 'Cooling', 'Peeling', 'Coring', 'Kneading', 'Greasing',
                   'Rolling', 'Flattening', 'Soaking', 'Unpacking'):
        assert needed in labels, needed


def test_each_verb_in_one_group(reasoner):
    seen = {}
    for g in reasoner.index.groups.values():
        for v in g.verbs:
            assert v not in seen, f'{v} in {seen.get(v)} and {g.label}'
            seen[v] = g.label
    assert seen['carve'] == 'Cutting' and seen['sliver'] == 'Slicing' and seen['mince'] == 'Dicing'
    assert seen['divide'] == 'Halving'


@pytest.mark.parametrize('verb,paper_core', TABLE1)
def test_table1(reasoner, verb, paper_core):
    res = reasoner.resolve(verb)
    if paper_core is None:
        assert res.match_kind == 'none' and 'not an action verb' in res.explanation
    else:
        assert res.match_kind == 'direct'
        assert res.action_core == reasoner.index.core_names[paper_core]


@pytest.mark.parametrize('step,verb,obj,sentence,core,names', TABLE4)
def test_table4(reasoner, step, verb, obj, sentence, core, names):
    res = reasoner.resolve(verb, object=obj, context=sentence)
    assert res.action_core == core
    assert [p.name for p in res.parameters][:len(names)] == names


def test_paper_tables_command(reasoner):
    res = check(reasoner)
    assert res['table1_ok'] == 20 and res['table4_ok'] == 13


def test_table4_values(reasoner):
    assert reasoner.resolve('drain').parameter('tool').value == 'sieve'
    assert reasoner.resolve('peel', object='the apple').parameter('tool').value == 'peeler'
    assert reasoner.resolve('peel', object='a banana').parameter('tool').value == 'hand'
    assert reasoner.resolve('core', object='the apple').parameter('tool').value == 'apple_cutter'
    assert reasoner.resolve('blend').parameter('tool').value == 'blender'
    r = reasoner.resolve('refrigerate', context='Refrigerate for an hour.')
    assert r.parameter('duration').numeric == 3600.0 and r.parameter('duration').source == 'recipe'
    assert r.parameter('destination').value == 'refrigerator'


def test_prior_tasks(reasoner):
    assert reasoner.resolve('dice').prior_tasks == ['Slicing', 'Julienning']
    assert reasoner.resolve('julienne').prior_tasks == ['Slicing']
    assert reasoner.resolve('quarter').prior_tasks == ['Halving']
    assert reasoner.resolve('slice').prior_tasks == []


def test_motion_parameters_with_units(reasoner):
    stir = reasoner.resolve('stir')
    assert stir.parameter('motion').value == 'circular'
    assert stir.parameter('radius_fraction_min').numeric == pytest.approx(0.7)
    assert stir.parameter('radius_fraction_max').numeric == pytest.approx(0.7)
    assert stir.parameter('radius_fraction_max').unit == '1'
    for verb, motion in (('whisk', 'whisking'), ('beat', 'beating'), ('fold', 'folding')):
        assert reasoner.resolve(verb).parameter('motion').value == motion
    pour = reasoner.resolve('pour', object='milk')
    assert pour.parameter('consistency').value == 'liquid'
    assert pour.parameter('pouring_angle_min').numeric == pytest.approx(math.radians(1), abs=1e-4)
    assert pour.parameter('pouring_angle_max').numeric == pytest.approx(math.radians(45), abs=1e-4)
    assert pour.parameter('pouring_angle_max').unit == 'rad'
    assert pour.parameter('pouring_duration').unit == 's'
    flour = reasoner.resolve('pour', object='2 cups of flour')
    assert flour.parameter('consistency').value == 'powder'
    assert flour.parameter('pouring_angle_max').numeric > pour.parameter('pouring_angle_max').numeric
    bake = reasoner.resolve('bake', context='Bake at 350 degrees F for 12 minutes.')
    assert bake.parameter('temperature_c').unit == 'degC'
    assert bake.parameter('temperature_c').numeric == pytest.approx(176.7, abs=0.1)
    assert bake.parameter('duration').numeric == 720.0
    for group in reasoner.index.groups.values():
        for p in group.parameters:
            if p.numeric is not None:
                assert p.unit in ('rad', 's', 'm', 'degC', '1'), (group.label, p)


def test_afghan_biscuits_food(reasoner):
    cons = {'butter': 'solid', 'sugar': 'powder', 'flour': 'powder', 'cocoa': 'powder', 'cornflakes': 'solid',
            'brown sugar': 'powder', 'milk': 'liquid', 'honey': 'semi_liquid'}
    for name, c in cons.items():
        food = reasoner.food(name)
        assert food is not None and food.consistency == c, name
    assert reasoner.food('200 g softened butter').symbol == 'butter'
    assert reasoner.food('1/2 cup brown sugar').symbol == 'brown_sugar'
    assert reasoner.food('the corn flakes').symbol == 'cornflakes'
    assert reasoner.food('a spaceship') is None


def test_labelled_set_outside_lexicon(reasoner):
    rows = load_labelled()
    assert len(rows) >= 150
    assert sum(1 for _v, c, _n in rows if c != 'none') >= 150
    valid = CORES | {'none'}
    for verb, core, _note in rows:
        assert core in valid, (verb, core)
        assert verb not in reasoner.index.lexicon, verb
        assert verb not in reasoner.index.non_actions, verb
    assert len({v for v, _c, _n in rows}) == len(rows)


def test_shipped_config_matches_defaults():
    cfg = load_config()
    assert cfg, 'config/akg_reasoner.yaml not found'
    defaults = ReasonerConfig()
    for k, v in cfg.items():
        d = getattr(defaults, k)
        assert (tuple(v) if isinstance(v, list) else v) == d, k
