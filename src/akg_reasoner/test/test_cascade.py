"""The matching cascade: every match kind, normalization, and the calibrated threshold."""
import pytest

from akg_reasoner import MATCH_KINDS
from akg_reasoner.evaluate import evaluate, load_labelled


@pytest.mark.parametrize('verb,core,group', [('lop', 'Cutting', 'Slicing'), ('scorch', 'Cook and cool', 'Frying')])
def test_synonym_stage_is_off_by_default_but_works(reasoner, verb, core, group):
    """The WordNet synonym stage is < 90% precise on a held-out fold: off in the shipped config, so the verb is
    none; the stage itself still places it when asked (akg-eval, or synonym_stage_enabled: true)."""
    assert not reasoner.config.synonym_stage_enabled
    assert reasoner.resolve(verb).match_kind == 'none'
    m, _why = reasoner.place(reasoner.normalize(verb), ('synonym',))
    assert m is not None and m.kind == 'synonym'
    info = reasoner.index.groups[m.group_iri]
    assert (info.core_label, info.label) == (core, group)


@pytest.mark.parametrize('verb,kind,core,group', [
    ('chop', 'direct', 'Cutting', 'Dicing'),
    ('Stirring', 'direct', 'Mixing', 'Stirring'),
    ('stirred in', 'direct', 'Mixing', 'Stirring'),
    ('Sauté', 'direct', 'Cook and cool', 'Frying'),
    ('preheat', 'direct', 'Cook and cool', 'Preheating'),
    ('reheat', 'prefix_trimmed', 'Cook and cool', 'Heating'),
    ('unroll', 'prefix_trimmed', 'Preparing', 'Rolling'),
    ('precook', 'prefix_trimmed', 'Cook and cool', 'Heating'),
    ('collect', 'similarity', 'Pick and place', None),
])
def test_match_kinds(reasoner, verb, kind, core, group):
    res = reasoner.resolve(verb)
    assert res.ok
    assert res.match_kind == kind, res.explanation
    assert res.action_core == core
    if group:
        assert res.action_group == group
    assert 0.0 < res.score <= 1.0
    assert res.explanation


@pytest.mark.parametrize('typo,fixed', [('stirr', 'stir'), ('wisk', 'whisk'), ('preheet', 'preheat'), ('kneed', 'knead')])
def test_spell_check(reasoner, typo, fixed):
    res = reasoner.resolve(typo)
    assert res.match_kind == 'direct' and res.via == fixed and res.score < 1.0
    assert 'spell-corrected' in res.explanation


def test_real_verbs_are_not_spell_corrected(reasoner):
    # 'wish' is one edit from the lexicon verb 'wash' but is an English verb itself
    res = reasoner.resolve('wish')
    assert res.via != 'wash' and 'spell' not in res.explanation


def test_none_explains(reasoner):
    res = reasoner.resolve('think')
    assert res.match_kind == 'none' and res.ok
    assert res.action_core == '' and res.parameters == []
    assert 'threshold' in res.explanation and 'Ask a human' in res.explanation


def test_prepare_is_not_trimmed(reasoner):
    assert reasoner.resolve('prepare').action_group == 'Preparing'
    assert reasoner.resolve('preserve').action_group != 'Placing'


def test_to_dict_contract(reasoner):
    d = reasoner.resolve('pour', object='the milk').to_dict()
    for key in ('verb', 'action_core', 'action_group', 'match_kind', 'score', 'parameters', 'prior_tasks',
                'explanation'):
        assert key in d
    assert d['match_kind'] in MATCH_KINDS
    for p in d['parameters']:
        assert {'name', 'value', 'unit', 'has_numeric', 'numeric_value'} <= set(p)
    assert d['parameters'][0] == {'name': 'object', 'value': 'milk', 'unit': '', 'has_numeric': False,
                                  'numeric_value': 0.0, 'source': 'recipe'}


def test_repeatable(reasoner):
    a = reasoner.resolve('grate', object='cheese').to_dict()
    b = reasoner.resolve('grate', object='cheese').to_dict()
    assert a == b


def test_similarity_stages_are_precise(reasoner):
    """The configured WordNet and embedding stages place only where they are >= 90% precise (labelled verbs)."""
    res = evaluate(reasoner, load_labelled(), folds=5)
    for stage in ('synonym', 'similarity'):
        alone = res['stage_alone'][stage]
        assert alone['placed'] >= 3, stage
        assert alone['precision'] >= 0.9, (stage, alone)
    assert res['stage_alone']['prefix_trimmed']['precision'] >= 0.9
