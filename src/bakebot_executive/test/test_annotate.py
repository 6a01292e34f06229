"""bakebot-plan-annotate agree: how often a second annotator writes the committed plan."""
from pathlib import Path

import yaml

from bakebot_executive import annotate as A
from bakebot_executive import corpus as C


def _recipe(tmp: Path, name: str, ingredients, plans) -> C.Recipe:
    texts = ['Beat the pecans.', 'Add the sugar and mix well.', 'Bake for 10 minutes.']
    doc = {'title': 'probe', 'ingredients': ingredients,
           'sentences': [{'text': t, 'plan': p} for t, p in zip(texts, plans)]}
    f = tmp / f'{name}.yaml'
    f.write_text(yaml.safe_dump(doc))
    return C.load_recipe(f)


def test_names_of_the_same_food_are_aligned_and_other_foods_are_not():
    got = A.align_names(['egg', 'walnuts', 'brown_sugar', 'milk'], ['eggs', 'chopped_walnuts', 'sugar', 'butter'])
    assert got == {'egg': 'eggs', 'walnuts': 'chopped_walnuts', 'brown_sugar': 'sugar'}
    assert A.align_names(['sugar', 'brown_sugar'], ['brown_sugar', 'sugar']) == {
        'sugar': 'sugar', 'brown_sugar': 'brown_sugar'}


def test_agreement_counts_strict_aligned_and_primitive_matches(tmp_path):
    ours = _recipe(tmp_path, 'ours', ['pecans', 'sugar'], ['pour(pecans); mix', 'pour(sugar); mix', 'bake(10m)'])
    same_but_names = _recipe(tmp_path, 'b', ['pecan', 'sugar'], ['pour(pecan); mix', 'pour(sugar); mix', 'bake(10m)'])
    other = _recipe(tmp_path, 'c', ['pecans', 'sugar'], ['pour(pecans); mix', 'pour(sugar)', 'bake(15m)'])
    res = A.agreement([(same_but_names, ours)])
    assert res['sentence_strict'] < 1 and res['sentence_aligned'] == 1 and res['recipe_aligned'] == 1
    assert res['ingredient_lists_equal'] == 1 and not res['disagreements']
    res = A.agreement([(other, ours), (ours, ours)])
    assert res['sentences'] == 6 and res['sentence_aligned'] == 4 / 6 and res['recipe_aligned'] == 0.5
    # 'bake(15m)' vs 'bake(10m)' has the same primitives; 'pour(sugar)' vs 'pour(sugar); mix' does not
    assert res['sentence_primitives'] == 5 / 6
    assert [d['text'] for d in res['disagreements']] == ['Add the sugar and mix well.', 'Bake for 10 minutes.']
