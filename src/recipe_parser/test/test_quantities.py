"""Durations and temperatures (no spaCy)."""
import pytest

from recipe_parser.quantities import find_durations, find_temperatures, parse_number


@pytest.mark.parametrize('text,seconds,span', [
    ('Set aside for 15 min then drain', 900, '15 min'),
    ('Bake about 15 minutes at 180°C', 900, '15 minutes'),
    ('Roast 50 minutes to 1 hour', 3300, '50 minutes to 1 hour'),
    ('Grill 2 minutes per side', 120, '2 minutes per side'),
    ('Refrigerate for an hour.', 3600, 'an hour'),
    ('bake for 35 to 45 minutes', 2400, '35 to 45 minutes'),
    ('simmer 6-8 minutes', 420, '6-8 minutes'),
    ('cook 1 1/2 hours', 5400, '1 1/2 hours'),
    ('chill overnight', 8 * 3600, 'overnight'),
    ('stir for 30 seconds', 30, '30 seconds'),
    ('rest for half an hour', 1800, 'half an hour'),
])
def test_durations(text, seconds, span):
    q = find_durations(text)
    assert len(q) == 1
    assert q[0].value == pytest.approx(seconds)
    assert q[0].unit == 's'
    assert text[q[0].start:q[0].end] == span


def test_temperatures_convert_fahrenheit():
    text = 'Bake about 15 minutes at 180°C (350°F).'
    qs = [q for q in find_temperatures(text) if q.value is not None]
    assert [q.text for q in qs] == ['180°C', '350°F']
    assert qs[0].value == pytest.approx(180.0)
    assert qs[1].value == pytest.approx(176.7, abs=0.1)
    assert all(q.unit == 'degC' for q in qs)
    assert text[qs[0].start:qs[0].end] == '180°C'


def test_temperature_without_scale_and_heat_levels():
    assert find_temperatures('Preheat oven to 400 degrees')[0].value == pytest.approx(204.4, abs=0.1)
    assert find_temperatures('heat to 180 degrees')[0].value == pytest.approx(180.0)
    heat = find_temperatures('cook over medium heat')
    assert heat and heat[0].text == 'medium heat' and heat[0].value is None


def test_no_false_quantities():
    assert find_durations('Add 2 cups of milk and 3 eggs.') == []
    assert find_temperatures('Add 2 cups of milk and 3 eggs.') == []


def test_parse_number():
    assert parse_number('1 1/2') == pytest.approx(1.5)
    assert parse_number('½') == pytest.approx(0.5)
    assert parse_number('an') == 1.0
    assert parse_number('x') is None
