"""recipe-parse: text, file, JSON and batch mode."""
import json

import pytest

from recipe_parser import cli, recipes


@pytest.fixture(autouse=True)
def _shared_parser(parser, monkeypatch):
    """Reuse the session parser instead of loading spaCy again in every CLI call."""
    import recipe_parser.parser as p
    monkeypatch.setattr(p, 'RecipeParser', lambda *a, **k: parser)


def test_json_output(capsys):
    assert cli.main(['Soften butter. Add sugar and beat to a cream.', '--json']) == 0
    obj = json.loads(capsys.readouterr().out)
    assert [v['lemma'] for v in obj['verbs']] == ['soften', 'add', 'beat']
    assert obj['verbs'][0]['start'] == 0 and obj['verbs'][0]['end'] == 6


def test_table_output_from_file(tmp_path, capsys):
    f = tmp_path / 'r.txt'
    f.write_text(recipes.load('afghan_biscuits'))
    assert cli.main(['-f', str(f)]) == 0
    out = capsys.readouterr().out
    assert 'Soften' in out and 'degC' in out and 'cocoa powder' in out


def test_refused_input_exit_code(capsys, tmp_path):
    f = tmp_path / 'bin'
    f.write_bytes(b'\x00\x01\x02\x03')
    assert cli.main(['-f', str(f), '--json']) == 1
    assert json.loads(capsys.readouterr().out)['ok'] is False
    assert cli.main(['-f', str(tmp_path / 'missing.txt')]) == 2


def test_batch(tmp_path, capsys):
    inp = tmp_path / 'in.jsonl'
    rows = [{'id': 'a', 'text': 'Soften butter.'}, {'id': 'b', 'text': ''},
            {'id': 'c', 'text': 'Add the sugar.', 'ingredients': ['75g sugar']}]
    inp.write_text('\n'.join(json.dumps(r) for r in rows) + '\nnot json\n')
    out = tmp_path / 'out.jsonl'
    assert cli.main(['--batch', str(inp), '--out', str(out), '--no-progress',
                     '--batch-size', '2', '--workers', '1']) == 0
    res = [json.loads(x) for x in out.read_text().splitlines()]
    assert [r['id'] for r in res] == ['a', 'b', 'c', 4]
    assert [r['ok'] for r in res] == [True, False, True, False]
    assert res[2]['verbs'][0]['arguments'][0]['resolved'] == ['sugar']
    assert 'invalid JSON' in res[3]['error']
