"""Shared fixtures: the spaCy model is loaded once per test session."""
from pathlib import Path

import pytest

FIXTURES = Path(__file__).resolve().parent / 'fixtures'


@pytest.fixture(scope='session')
def parser():
    from recipe_parser import RecipeParser
    return RecipeParser()


@pytest.fixture(scope='session')
def fixtures_dir():
    return FIXTURES
