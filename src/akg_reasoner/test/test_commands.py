"""The commands: akg-resolve (JSON contract) and akg-coverage over the three corpus formats."""
import json

import pytest

from akg_reasoner import Reasoner, cli, coverage


@pytest.fixture(autouse=True)
def shared_reasoner(reasoner, monkeypatch):
    """The commands build their reasoner with the shipped config: reuse the session's one (same config)."""
    monkeypatch.setattr(Reasoner, 'from_default_graph', classmethod(lambda cls, **kw: reasoner))


def test_resolve_json(capsys):
    rc = cli.main(['chop', '--object', 'the onions', '--json'])
    d = json.loads(capsys.readouterr().out)
    assert rc == 0
    assert d['verb'] == 'chop' and d['action_core'] == 'Cutting' and d['action_group'] == 'Dicing'
    assert d['match_kind'] == 'direct' and d['score'] == 1.0 and d['prior_tasks'] == ['Slicing', 'Julienning']
    assert {'name': 'tool', 'value': 'knife', 'unit': ''}.items() <= d['parameters'][1].items()
    assert d['explanation']


def _graph_objects(reasoner, pattern: str):
    """Symbols of ?o in the pattern, straight from the graph (akg:symbol, else the label made symbolic)."""
    r = reasoner.query(f'SELECT DISTINCT ?s WHERE {{ {pattern} ?o rdfs:label ?l OPTIONAL {{ ?o akg:symbol ?y }} '
                       f'BIND(COALESCE(?y, REPLACE(LCASE(?l), " ", "_")) AS ?s) }}')
    assert r.ok, r.error
    return sorted(row[0].strip('"') for row in r.rows)


@pytest.mark.parametrize('verb,food,key', [('quarter', 'the apple', 'Apple'), ('peel', 'a ripe banana', 'Banana'),
                                           ('dice', 'the carrots', 'Carrot')])
def test_resolve_json_has_inputs_results_tool_and_peeling_tool(reasoner, capsys, verb, food, key):
    assert cli.main([verb, '--object', food, '--json']) == 0
    d = json.loads(capsys.readouterr().out)
    k = d['knowledge']
    group = f"akg:{d['action_group']}"
    # every answer is the graph's: the same facts as a direct query of the task and the food
    assert k['inputs']['found'] and sorted(k['inputs']['symbols']) == _graph_objects(reasoner, f'{group} akg:hasInputObject ?o .')
    assert k['results']['found']
    assert set(_graph_objects(reasoner, f'{group} akg:hasResultObject ?o .')) <= set(k['results']['symbols'])
    food_tool = _graph_objects(reasoner, f'{group} akg:toolFromFood ?p . akg:{key} ?p ?o .')
    assert k['tool']['found'] and k['tool']['symbols'][0] == (food_tool or ['knife'])[0]
    assert k['peeling_tool']['found'] and [k['peeling_tool']['symbols'][0]] == _graph_objects(reasoner, f'akg:{key} akg:peelWith ?o .')
    assert k['peeling_tool']['food'] and k['tool']['query']


def test_resolve_json_says_what_the_graph_does_not_know(capsys):
    assert cli.main(['quarter', '--object', 'the widget', '--json']) == 0
    k = json.loads(capsys.readouterr().out)['knowledge']
    assert k['inputs']['found'] and not k['peeling_tool']['found'] and 'not a food' in k['peeling_tool']['text']
    assert cli.main(['stir', '--json']) == 0
    k = json.loads(capsys.readouterr().out)['knowledge']
    assert not k['peeling_tool']['found'] and not k['inputs']['found']


def test_resolve_text_and_exit_codes(capsys):
    assert cli.main(['set', 'aside']) == 0
    assert 'Pick and place / Placing' in capsys.readouterr().out
    assert cli.main(['think']) == 1
    assert 'no action' in capsys.readouterr().out
    assert cli.main(['stir"};DROP']) == 2


@pytest.fixture()
def corpora(tmp_path):
    brat = tmp_path / 'brat' / 'train'
    brat.mkdir(parents=True)
    (brat / 'r1.ann').write_text('T1\tAC 0 4\tStir\nT2\tFOOD 5 10\tflour\nT3\tAC 12 16\tbake\n', encoding='utf-8')
    (brat / 'r2.ann').write_text('T1\tAC 0 5\tthink\nT2\tAC 6 12\tstir in\n', encoding='utf-8')
    parsed = tmp_path / 'parsed.jsonl'
    parsed.write_text('\n'.join(json.dumps(r) for r in [
        {'id': 'a', 'verbs': [{'lemma': 'heat', 'lemma_untrimmed': 'preheat', 'particle': ''}, {'lemma': 'bake'}]},
        {'id': 'b', 'verbs': [{'lemma': 'set', 'particle': 'aside'}, {'lemma': 'wonder'}]}]) + '\n', encoding='utf-8')
    texts = tmp_path / 'texts.jsonl'
    texts.write_text(json.dumps({'id': 't1', 'text': 'Preheat the oven to 180 C. Stir the flour into the butter. '
                                 'Bake for 15 minutes.'}) + '\n', encoding='utf-8')
    return tmp_path


def test_coverage_brat(reasoner, corpora):
    recipes, name = coverage.read_corpus(corpora / 'brat')
    assert 'brat' in name and sorted(r.id for r in recipes) == ['train/r1', 'train/r2']
    s = coverage.analyse(reasoner, recipes)
    assert s['verb_tokens'] == 4 and s['none_tokens'] == 1
    assert s['stages'][0]['tokens'] == 3
    assert s['recipes_fully_covered']['direct']['recipes'] == 1
    assert s['table1'][0]['count'] == 1


def test_coverage_parsed_output(reasoner, corpora):
    recipes, _ = coverage.read_corpus(corpora / 'parsed.jsonl')
    assert recipes[0].verbs == ['preheat', 'bake'] and recipes[1].verbs == ['set aside', 'wonder']
    s = coverage.analyse(reasoner, recipes)
    assert s['verb_tokens'] == 4
    assert len(s['sweep']) > 10 and s['sweep'][0]['tokens_cascade'] >= s['sweep'][-1]['tokens_cascade']


def test_coverage_command_with_plots(corpora, capsys):
    out = corpora / 'out'
    rc = coverage.main([str(corpora / 'texts.jsonl'), '--out', str(out), '--no-progress', '--workers', '1'])
    text = capsys.readouterr().out
    assert rc == 0 and 'Table 1' in text
    for name in ('summary.json', 'table1.csv', 'fig5_threshold_tokens.png', 'fig6_threshold_recipes.png',
                 'fig7_per_core.png'):
        assert (out / name).stat().st_size > 0, name
    s = json.loads((out / 'summary.json').read_text())
    verbs = {r['verb'] for r in s['table1']}
    assert {'preheat', 'bake'} <= verbs
    assert (out / 'fig5_threshold_tokens.png').read_bytes()[:4] == b'\x89PNG'


def test_coverage_bad_corpus(tmp_path, capsys):
    bad = tmp_path / 'bad.jsonl'
    bad.write_text('{"id": 1}\nnot json\n', encoding='utf-8')
    assert coverage.main([str(bad), '--no-progress', '--workers', '1']) == 1   # analysed without them, listed
    err = capsys.readouterr().err
    assert '2 records left out' in err and 'neither "verbs" nor "text"' in err and 'line 2' in err
    assert coverage.main([str(tmp_path / 'missing.jsonl')]) == 2


def test_coverage_sharded_summary_equals_plain(reasoner, tmp_path):
    """akg-coverage over shards (bakebot_batch, in process) gives the summary of the plain in-process run."""
    pytest.importorskip('bakebot_batch.runner')
    verbs = [['preheat', 'bake'], ['whisk', 'fold in'], ['mix', 'wonder', 'pour'], ['set aside'], ['beat', 'mix']]
    corpus = tmp_path / 'parsed.jsonl'
    corpus.write_text(''.join(json.dumps({'id': f'v{i}', 'verbs': [{'lemma': v} for v in verbs[i % 5]]}) + '\n'
                              for i in range(23)))
    out = tmp_path / 'out'
    assert coverage.main([str(corpus), '--out', str(out), '--workers', '1', '--shard-size', '4', '--no-progress']) == 0
    assert len(list((out / 'shards').glob('*.jsonl'))) == 6
    recipes, name = coverage.read_corpus(corpus)
    plain = coverage.analyse(reasoner, recipes) | {'extractor': name, 'corpus': corpus.name}
    saved = json.loads((out / 'summary.json').read_text())
    saved.pop('estimated_precision')      # the labelled set's estimate (or why none): not part of analyse()
    assert saved == json.loads(json.dumps(plain))


def test_estimated_precision_weights_stage_precision_by_corpus_counts():
    summary = {'verb_tokens': 1000, 'stages': [
        {'stage': 'direct', 'tokens': 800}, {'stage': 'prefix_trimmed', 'tokens': 0},
        {'stage': 'synonym', 'tokens': 50}, {'stage': 'similarity', 'tokens': 50}]}
    labelled = {'sample': 'heldout.tsv', 'judged_tokens': 300, 'stages': {
        'direct': {'placed': 200, 'right': 190, 'precision': 0.95}, 'similarity': {'placed': 20, 'right': 18, 'precision': 0.9}}}
    ep = coverage.estimate_precision(summary, labelled)
    assert ep['estimated_precision'] == pytest.approx((800 * 0.95 + 50 * 0.9) / 850)
    assert ep['unjudged_tokens'] == 50 and ep['per_stage']['synonym']['precision'] is None
    assert ep['lower_bound'] == pytest.approx((800 * 0.95 + 50 * 0.9) / 900)
    assert ep['placed_share'] == pytest.approx(0.9) and 'prefix_trimmed' not in ep['per_stage']


def test_coverage_without_labelled_set_says_so(corpora, capsys, monkeypatch):
    monkeypatch.delenv('BAKEBOT_RISEC_DIR', raising=False)
    coverage.main([str(corpora / 'brat'), '--no-progress', '--json'])
    d = json.loads(capsys.readouterr().out)
    assert d['estimated_precision']['available'] is False and 'labelled set' in d['estimated_precision']['why']
