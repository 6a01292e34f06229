"""Layout and input validation (no spaCy)."""
import pytest

from recipe_parser import recipes
from recipe_parser.ingredients import ingredient_name, resolve
from recipe_parser.text import InputError, Limits, layout, validate


def test_afghan_layout_splits_ingredients():
    text = recipes.load('afghan_biscuits')
    lay = layout(text)
    kinds = [ln.kind for ln in lay.lines if ln.kind != 'blank']
    assert kinds[0] == 'title'
    assert kinds.count('ingredient') == 5
    assert kinds.count('instruction') == 6
    assert len(lay.parse_text) == len(text)
    # ingredient lines are blanked, instruction text is kept (first letter lowercased)
    assert 'butter' not in lay.parse_text[:lay.parse_text.index('soften')]
    assert 'soften butter.' in lay.parse_text
    assert len(lay.steps) == 6


def test_numbered_steps_are_blanked_and_counted():
    text = '1) Preheat oven.\n2) Beat the eggs.\nStep 3: Bake.'
    lay = layout(text)
    assert len(lay.steps) == 3
    assert '1)' not in lay.parse_text and 'Step 3' not in lay.parse_text
    assert lay.parse_text.index('preheat') == text.index('Preheat')


def test_ingredients_header_section():
    text = 'Ingredients:\nsalt\n2 eggs\nDirections:\nBeat the eggs.'
    lay = layout(text)
    assert lay.ingredient_lines == ['salt', '2 eggs']


@pytest.mark.parametrize('bad,needle', [
    ('', 'empty'), ('   \n\t ', 'empty'), (b'\x00\x01\x02\xff\xfe', 'binary'),
    ('<html><body><p>Mix</p></body></html>', 'HTML'), ('😀😀😀 🍪', 'no words'),
    ('把黄油软化，加入糖打成奶油状。', 'English'), ('x' * 200_001, 'limit'), (42, 'text'),
    ('abc\x00def', 'binary'),
    ('Mélanger la farine et le sucre dans un grand bol. Ajouter les oeufs un par un, puis '
     'verser le lait chaud.', 'English'),
])
def test_validate_refuses_bad_input(bad, needle):
    with pytest.raises(InputError, match=needle):
        validate(bad, Limits(max_bytes=200_000))


def test_validate_accepts_text_with_emoji():
    assert validate('Mix the flour 🍪 well.', Limits()) == 'Mix the flour 🍪 well.'


def test_ingredient_names_and_resolution():
    assert ingredient_name('200g (7 oz) butter') == 'butter'
    assert ingredient_name('50g cornflakes (or crushed weetbix)') == 'cornflakes'
    assert ingredient_name('2 cups all-purpose flour, sifted') == 'all-purpose flour'
    names = ['butter', 'sugar', 'flour', 'cocoa powder', 'milk']
    assert resolve('the remaining ingredients', names, ['butter', 'sugar']) == \
        ['flour', 'cocoa powder', 'milk']
    assert resolve('the dry ingredients', names, []) == ['sugar', 'flour', 'cocoa powder']
    assert resolve('cocoa', names, []) == ['cocoa powder']
