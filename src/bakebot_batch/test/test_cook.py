"""bakebot-batch in process: real parser, reasoner, plan model and headless PyBullet kitchen."""
import json

from bakebot_batch import cli


def test_batch_report(tmp_path, capsys):
    recipes = tmp_path / 'recipes.jsonl'
    recipes.write_text('\n'.join([json.dumps({'id': 'oven', 'text': 'Preheat the oven to 180 C.'}),
                                  json.dumps({'id': 'serve', 'text': 'Preheat the oven to 200 C. Serve the cake.'}),
                                  '{broken']) + '\n')
    out = tmp_path / 'out'
    assert cli.main([str(recipes), '--out', str(out), '--workers', '1', '--no-progress', '--json']) == 0
    recs = {r['id']: r for r in map(json.loads, (out / 'shards' / 'part-00000.jsonl').read_text().splitlines())}
    oven, serve = recs['oven'], recs['serve']
    assert oven['outcome'] == 'done' and oven['sentences_by_robot'] == oven['sentences'] == 1
    assert [s['by'] for s in oven['steps']] == ['robot'] and oven['sim_s'] > 0 and oven['wall_s'] > 0
    assert 'preheat' in oven['plan'][0]
    assert serve['sentences'] == 2 and serve['sentences_by_robot'] == 1
    assert {(s['verb'], s['by']) for s in serve['steps']} >= {('serve', 'unsupported')}
    assert recs['3']['ok'] is False and 'line 3' in recs['3']['error']
    s = json.loads(capsys.readouterr().out)
    assert s['recipes'] == 3 and s['recipes_ok'] == 2 and s['recipes_fully_by_robot'] == 1
    assert s['sentences'] == 3 and s['sentences_by_robot'] == 2 and s['top_unsupported_verbs'] == [['serve', 1]]
    for name in ('summary.json', 'report.md', 'steps_by_primitive.png', 'sentence_share.png', 'cost.png'):
        assert (out / name).stat().st_size > 0
    assert (out / 'cost.png').read_bytes()[:4] == b'\x89PNG'
