"""Cutting and mixing knowledge: the facts in the graph, the parameterised queries, akg-ask's reading of questions."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from rdflib import URIRef

from akg_reasoner.ask import ask, parse
from akg_reasoner.graph import AKG
from akg_reasoner.knowledge import QUERIES, STATS, Knowledge, filtering_runner, local_runner
from akg_reasoner.normalize import clean_text

PKG = Path(__file__).resolve().parents[1]


@pytest.fixture(scope='module')
def knowledge(reasoner):
    """Knowledge over the reasoner's own bounded /akg/query path, with initBindings."""
    return Knowledge(local_runner(reasoner.query))


@pytest.fixture(scope='module')
def remote_like(reasoner):
    """Knowledge as over the ROS service: text-only queries (no bindings), rows filtered on the client."""
    def run_text(text):
        res = reasoner.query(text)
        assert res.ok and not res.truncated, res.error
        return res.columns, res.rows
    return Knowledge(filtering_runner(run_text))


def test_cutting_inputs_results_and_prior_tasks(knowledge):
    assert knowledge.task_inputs('quartering').symbols == ['half']
    assert knowledge.task_inputs('julienne').symbols == ['slice']
    assert knowledge.task_inputs('dicing').symbols == ['stripe']
    assert knowledge.task_inputs('halve').symbols == ['whole_food']
    dicing = knowledge.task_results('dicing')
    assert dicing.symbols == ['cube'] and dicing.details['remainder'] == ['stripe'] and 'cubes' in dicing.text
    assert knowledge.task_results('chop').symbols == ['cube']          # a verb of the Dicing group
    halving = knowledge.task_results('halving')
    assert halving.symbols == ['half'] and halving.details['count'] == 2 and '2 halves' in halving.text
    assert knowledge.task_results('quartering').symbols == ['quarter']
    assert knowledge.task_results('wedging').symbols == ['wedge']
    assert knowledge.task_results('slicing').symbols == ['slice']
    coring = knowledge.task_results('coring')
    assert coring.details['removes'] == ['core', 'pit'] and 'without its core or pit' in coring.text
    assert knowledge.prior_tasks('dicing').values == ['Slicing', 'Julienning']
    assert knowledge.prior_tasks('quartering').values == ['Halving']
    assert knowledge.prior_tasks('deseeding').values == ['Halving']
    slicing = knowledge.prior_tasks('slicing')
    assert slicing.found and slicing.values == [] and 'no prior task' in slicing.text
    assert knowledge.repetitions('quartering').details == {'repetitions': '1', 'minimum': None}
    assert knowledge.repetitions('slice').details == {'repetitions': '6', 'minimum': '1'}
    assert knowledge.position('halving').symbols == ['halving_position']


def test_tools_per_food_and_task(knowledge):
    assert knowledge.peeling_tool('mango').symbols[0] == 'peeler'
    assert knowledge.peeling_tool('bananas').symbols[0] == 'hand'
    assert knowledge.peeling_tool('a ripe avocado').symbols[0] == 'spoon'
    assert knowledge.peeling_tool('walnuts').symbols[0] == 'nutcracker'
    assert knowledge.peeling_tool('ginger').symbols[0] == 'spoon'
    assert knowledge.tools('core', 'the apples').symbols[0] == 'apple_cutter'
    assert knowledge.tools('pit', 'cherries').symbols[0] == 'cherry_pitter'
    assert knowledge.tools('hull', 'strawberries').symbols[0] == 'paring_knife'
    assert knowledge.tools('slice', 'bread').symbols[0] == 'bread_knife'
    spiral = knowledge.tools('spiralize', 'zucchini')
    assert spiral.symbols[0] == 'spiralizer' and spiral.details['source'] == 'task'
    apple = knowledge.food_tools('apple')
    assert apple.details['per_task']['Peeling'] == 'peeler' and apple.details['per_task']['Coring'] == 'apple cutter'


def test_parts_and_edibility(knowledge):
    eaten = knowledge.parts('apple', eaten=True)
    assert set(eaten.symbols) == {'flesh', 'peel'}
    not_eaten = knowledge.parts('apples', eaten=False)
    assert 'core' in not_eaten.symbols and 'peel' not in not_eaten.symbols
    parts = {p['part']: p for p in knowledge.parts('apple').details['parts']}
    assert parts['core']['edibility'] == 'should be avoided' and parts['core']['removed_by'] == 'Coring'
    avocado = {p['part']: p['edibility'] for p in knowledge.parts('avocado').details['parts']}
    assert avocado == {'flesh': 'edible', 'peel': 'must be avoided', 'pit': 'must be avoided'}
    assert knowledge.parts('banana', part='peel').details == {'edibility': 'must be avoided', 'eaten': False}
    assert knowledge.parts('kiwi', part='peel').details['eaten'] is True
    assert not knowledge.parts('banana', part='pit').found


def test_mixing_motion_tool_container_per_ingredient_type(knowledge):
    eggs = knowledge.mixing('whisking', ['eggs'])
    assert (eggs.details['motion'], eggs.details['tool'], eggs.details['container']) == \
        ('orbital (whirlstorm) motion', 'whisk', 'bowl')
    assert eggs.details['source'] == 'WhiskLiquid'
    cream = knowledge.mixing('cream', ['butter', 'sugar'])          # a verb of Beating; solid + powder
    assert cream.symbols == ['beating', 'hand_mixer', 'mixing_bowl'] and cream.details['source'] == 'BeatSolidPowder'
    assert knowledge.mixing('beat', ['honey']).symbols[0] == 'beating'
    assert knowledge.mixing('beat', ['honey', 'milk']).symbols[0] == 'orbital_then_beating'
    assert knowledge.mixing('stir', ['milk']).symbols == ['circular', 'wooden_spoon', 'saucepan']
    assert knowledge.mixing('fold', ['flour', 'egg whites']).details['source'] == 'FoldAny'
    three = knowledge.mixing('stir', ['milk', 'flour', 'honey'])      # no rule for three types: the task's defaults
    assert three.found and three.details['source'] == 'task default' and three.symbols[0] == 'circular'
    assert knowledge.tools('whisk', 'eggs').symbols == ['whisk']


def test_unknown_names_are_not_in_the_graph(knowledge, reasoner):
    n = reasoner.graph_size()
    for ans, text in [(knowledge.task_inputs('brunoise'), "'brunoise' is not a task in the graph"),
                      (knowledge.peeling_tool('durian'), "'durian' is not a food in the graph"),
                      (knowledge.mixing('whisk', ['unobtainium']), "'unobtainium' is not a food in the graph"),
                      (knowledge.parts('x" } ; DROP ALL #'), 'is not a food in the graph'),
                      (knowledge.task_inputs('stirring'), 'no input object for Stirring'),
                      (knowledge.parts('kiwi', part='gills'), "'gills' is not a food part")]:
        assert not ans.found and text in ans.text, ans.text
    assert reasoner.graph_size() == n


def test_queries_are_bound_not_pasted(reasoner):
    """The templates hold no user text: a binding narrows the rows, an unbound template answers for every task."""
    for name, text in QUERIES.items():
        assert reasoner.query(text, max_rows=1000).ok, name
    bound = reasoner.query(QUERIES['input'], bindings={'task': URIRef(AKG.Quartering)})
    unbound = reasoner.query(QUERIES['input'])
    assert bound.ok and bound.rows == [[AKG.Quartering.n3(), AKG.Halve.n3()]]
    assert len(unbound.rows) > 10 and bound.rows[0] in unbound.rows


def test_remote_path_gives_the_same_answers(knowledge, remote_like):
    for q in ('what is the input of quartering?', 'what peels a mango?', 'which parts of an apple are eaten?',
              'which tool and motion for whisking eggs?', 'what does dicing give?', 'what is the input of brunoising?'):
        assert ask(remote_like, q).to_dict() == ask(knowledge, q).to_dict(), q


def test_graph_holds_the_knowledge_for_every_produce(reasoner):
    """Every fruit, vegetable, nut and herb has a cutting tool and parts with an edibility; every cutting task an
    input and a result; every tool a food property names exists."""
    P = 'PREFIX akg: <http://bakebot-akg.invalid/akg#> PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> '
    lacking = reasoner.query(P + 'SELECT ?f WHERE { VALUES ?c { akg:Fruit akg:Vegetable akg:Nut akg:Herb } ?f a ?c . '
                                 'FILTER NOT EXISTS { ?f akg:cutWith ?t } }')
    assert lacking.ok and lacking.rows == []
    no_parts = reasoner.query(P + 'SELECT ?f WHERE { VALUES ?c { akg:Fruit akg:Vegetable akg:Nut } ?f a ?c . '
                                  'FILTER NOT EXISTS { ?f ?p ?part . ?p rdfs:subPropertyOf akg:hasPart } }')
    assert no_parts.ok and no_parts.rows == []
    produce = reasoner.query(P + 'SELECT (COUNT(?f) AS ?n) WHERE { VALUES ?c { akg:Fruit akg:Vegetable akg:Nut akg:Herb } '
                                 '?f a ?c }')
    assert int(produce.rows[0][0].split('"')[1]) >= 60
    cutting = reasoner.query(P + 'SELECT ?g WHERE { ?g akg:partOfCore akg:Cutting . '
                                 'FILTER NOT EXISTS { ?g akg:hasInputObject ?i . ?g akg:hasResultObject ?r } }')
    assert cutting.ok and cutting.rows == []
    dangling = reasoner.query(P + 'SELECT ?t WHERE { ?g akg:toolFromFood ?p . ?f ?p ?t . '
                                  'FILTER NOT EXISTS { ?t rdfs:label ?l } }')
    assert dangling.ok and dangling.rows == []


@pytest.mark.parametrize('question,kinds,task,foods,expect', [
    ('When quartering an apple, what is the input?', ['input'], 'quartering', ['apple'], 'Quartering takes in a half.'),
    ('What does dicing give?', ['result'], 'dicing', [], 'Dicing gives cubes'),
    ('What peels a mango?', [], 'peels', ['mango'], 'A peeler peels a mango.'),
    ('Which parts of an apple are eaten?', ['parts'], '', ['apple'], 'eaten: flesh and peel'),
    ('Which tool and motion for whisking eggs?', ['tool', 'motion'], 'whisking', ['eggs'],
     'motion orbital (whirlstorm) motion, tool whisk'),
    ('How do I cream butter and sugar?', ['motion'], 'cream', ['butter', 'sugar'], 'tool hand mixer'),
    ('Where do I cut when halving a lemon?', ['position'], 'halving', ['lemon'], 'halving position'),
    ('What must I do before dicing an onion?', ['prior'], 'dicing', ['onion'], 'Slicing -> Julienning'),
    ('How many times do I slice a cucumber?', ['repetitions'], 'slice', ['cucumber'], '6 repetitions'),
    ('Can I eat the peel of a kiwi?', ['parts'], '', ['kiwi'], 'Kiwi peel: eaten'),
    ('What do I core an apple with?', ['tool'], 'core', ['apple'], 'an apple cutter'),
    ('Which tool deseeds a bell pepper?', ['tool'], 'deseeds', ['bell pepper'], 'a knife'),
])
def test_ask_reads_questions(knowledge, question, kinds, task, foods, expect):
    q = parse(knowledge, clean_text(question, 'q', 500, True))
    assert (q.kinds, q.task, q.foods) == (kinds, task, foods)
    res = ask(knowledge, question)
    assert res.ok and res.found and expect in res.text, res.text


@pytest.mark.parametrize('question,expect', [
    ('What peels a durian?', "'durian' is not a food in the graph"),
    ('What is the input of brunoising?', "'brunoising' is not a task in the graph"),
    ('What is the input?', 'names no task of the graph'),
    ('Tell me a joke', 'asks nothing the graph answers'),
])
def test_ask_says_what_is_not_in_the_graph(knowledge, question, expect):
    res = ask(knowledge, question)
    assert res.ok and not res.found and expect in res.text, res.text


@pytest.mark.parametrize('bad', ['', '   ', 'x' * 600, 'what\x00peels', 12, None, '搅拌'])
def test_ask_bad_input(knowledge, bad):
    res = ask(knowledge, bad)
    assert not res.found and (not res.ok or 'nothing the graph answers' in res.text)


def test_akg_ask_command():
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(PKG)] + sys.path))
    run = lambda *a: subprocess.run([sys.executable, '-m', 'akg_reasoner.ask', *a], cwd=PKG, env=env,  # noqa: E731
                                    capture_output=True, text=True, timeout=120)
    out = run('what is the input of quartering?', '--json')
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d['found'] and d['answers'][0]['symbols'] == ['half']
    out = run('what peels a durian?')
    assert out.returncode == 1 and 'not a food in the graph' in out.stdout
    assert run('what\x07').returncode == 2
    out = run('--stats', '--baseline', 'HEAD', '--json')
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert set(d['now']) == set(STATS) and d['now']['mixing rules (task + ingredient types)'] >= 30
    assert d['now']['triples'] > 0 and d['before']['triples'] > 0


def test_answer_rate_on_questions_from_the_reference_graph(knowledge):
    """akg-ask --eval: every written question is answered, and the answers agree with the reference graph's facts
    except where this graph knows otherwise (an avocado is scooped out of its peel with a spoon)."""
    from akg_reasoner.ask import evaluate
    rates = evaluate(knowledge)
    assert set(rates) == {'prior', 'repetitions', 'position', 'input', 'result', 'peeling_tool', 'tool',
                          'edible_parts'}
    assert all(c['answered'] == c['questions'] for c in rates.values()), rates
    agree = sum(c['agree'] for c in rates.values())
    total = sum(c['questions'] for c in rates.values())
    assert total >= 40 and agree >= total - 1, rates
