"""bakebot-plan / bakebot-plan-eval command line contract."""
import json

from bakebot_executive import cli
from bakebot_executive import corpus as C
from bakebot_executive import inference as I


def test_plan_json_contract(capsys):
    rc = cli.plan_main(['--json', '--no-akg', 'Preheat the oven to 350°F. Cream the butter and sugar. '
                        'Spread in a greased pan. Bake for 25 minutes.'])
    assert rc == 0
    d = json.loads(capsys.readouterr().out)
    assert [s['index'] for s in d['sentences']] == [0, 1, 2, 3]
    for s in d['sentences']:
        assert isinstance(s['text'], str) and isinstance(s['actions'], list)
        assert s['start'] < s['end']
        for a in s['actions']:
            assert set(a) == {'primitive', 'args', 'verb_index', 'akg_core'}
            assert a['verb_index'] is None or isinstance(a['verb_index'], int)
    first = d['sentences'][0]['actions']
    assert first[0]['primitive'] == 'preheat' and first[0]['args'] == {'temperature_c': 177}
    assert [a['primitive'] for a in d['sentences'][-1]['actions']] == ['bake']
    assert d['sentences'][-1]['actions'][0]['args']['duration_s'] == 1500
    assert set(d['ingredients']) == {'butter', 'sugar'}


def test_plan_table_and_file(tmp_path, capsys):
    f = tmp_path / 'r.txt'
    f.write_text('Shortbread\n250g butter\n110g caster sugar\n\nCream the butter and sugar together.\n'
                 'Press into a tin.\nBake for 45 minutes at 160°C.\n')
    assert cli.plan_main(['-f', str(f), '--no-akg']) == 0
    out = capsys.readouterr().out
    assert out.startswith('ingredients: butter, sugar')
    lines = out.splitlines()
    assert 'Cream the butter and sugar together.' in lines[2]
    assert lines[2].endswith('pour(butter, bowl); pour(sugar, bowl); mix(bowl)')
    assert lines[3].endswith('scrape()') and 'bake(sheet, 45 min)' in lines[4]


def test_plan_errors(capsys, tmp_path):
    assert cli.plan_main(['   ']) == 2
    assert 'empty recipe text' in capsys.readouterr().err
    assert cli.plan_main(['-f', str(tmp_path / 'missing.txt')]) == 2
    assert 'error' in capsys.readouterr().err


def test_evaluate_reports_exact_match():
    inferencer = I.PlanInferencer.load_default()
    recipes = [r for r in C.load_split('own') if r.name == 'afghan_biscuits']
    res = cli.evaluate(inferencer, recipes, 'without_akg', None)
    assert res['sentences'] == 6 and res['recipes'] == 1
    assert res['sentence_exact'] == 1.0 and res['recipe_exact'] == 1.0 and res['no_human_share'] == 1.0
