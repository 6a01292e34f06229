"""Packaged example recipes (short quotes from the two papers' figures).

``afghan_biscuits``: BakeBot paper Fig. 4 (title, ingredient lines and instructions).
``apple_almond_chutney``: AKG paper section 3.5, the recipe of Table 4.
"""
from __future__ import annotations

from pathlib import Path
from typing import List

RECIPE_DIR = Path(__file__).resolve().parent / 'data' / 'recipes'


def names() -> List[str]:
    """Return the names of the packaged recipes."""
    return sorted(p.stem for p in RECIPE_DIR.glob('*.txt'))


def load(name: str) -> str:
    """Return the text of a packaged recipe, e.g. ``load('afghan_biscuits')``."""
    path = RECIPE_DIR / f'{name}.txt'
    if not path.is_file():
        raise KeyError(f'no packaged recipe {name!r}; have {names()}')
    return path.read_text(encoding='utf-8')
