"""Small pure functions: quantities, normalization, the embedding table."""
import pytest

from akg_reasoner import quantities
from akg_reasoner.embedding import TableEmbedder
from akg_reasoner.normalize import InputError, clean_text, destination_from, object_symbol, trim_prefix


@pytest.mark.parametrize('text,dur,temp', [
    ('Bake for 15 minutes at 180 C.', 900.0, 180.0),
    ('Bake at 350 degrees F for 10-12 min.', 660.0, 176.7),
    ('Heat oil to 370 degrees F (185 degrees C).', None, 187.8),
    ('Refrigerate for an hour.', 3600.0, None),
    ('Chill 2 hours.', 7200.0, None),
    ('Add 2 c flour.', None, None),
    ('Preheat oven to 180°C.', None, 180.0),
])
def test_quantities(text, dur, temp):
    assert quantities.duration_s(text) == dur
    assert quantities.temperature_c(text) == temp


def test_normalization_helpers():
    assert clean_text('  Sauté  ', 'verb', 64) == 'saute'
    with pytest.raises(InputError):
        clean_text('x' * 65, 'verb', 64)
    known = {'heat', 'roll', 'pare', 'serve'}.__contains__
    assert trim_prefix('reheat', known, ()) == ('re', 'heat')
    assert trim_prefix('unroll', known, ()) == ('un', 'roll')
    assert trim_prefix('prepare', known, {'prepare'}) is None
    assert trim_prefix('reserve', known, {'reserve'}) is None
    assert object_symbol('1/2 cup Brown Sugar') == 'brown_sugar'
    assert destination_from('Put into a blender.') == 'blender'
    assert destination_from('Heat to 180 C.') == ''


def test_vector_table_covers_lexicon(reasoner):
    table = TableEmbedder()
    assert len(table) > 8000
    # every single-word WordNet verb has a vector; phrases and words added to the lexicon later are matched
    # directly and only missing as similarity targets until the table is rebuilt (needs torch)
    missing = [v for v in reasoner.index.lexicon if table.vector(v) is None and ' ' not in v
               and reasoner.wordnet.is_verb(v)]
    assert not missing, f'rebuild data/verb_vectors.npz (tools/build_verb_vectors.py): {missing}'
    a, b, c = table.vector('stir'), table.vector('whisk'), table.vector('hope')
    assert float(a @ b) > float(a @ c)
