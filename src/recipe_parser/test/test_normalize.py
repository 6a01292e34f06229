"""Verb normalisation (lexicon, prefix trimming, spell check)."""
from recipe_parser.normalize import SpellFixer, clean, is_known_verb, trim_prefix


def test_prefix_trimming():
    assert trim_prefix('preheat') == 'heat'
    assert trim_prefix('reheat') == 'heat'
    assert trim_prefix('unwrap') == 'wrap'
    # lexicalised prefixes stay
    for v in ('remove', 'return', 'prepare', 'refrigerate', 'reduce', 'press', 'reserve'):
        assert trim_prefix(v) == v


def test_clean_and_lexicon():
    assert clean('Sauté!') == 'saute'
    assert is_known_verb('peel') and is_known_verb('soften') and not is_known_verb('oven')


def test_spell_fix_only_unknown_words():
    sf = SpellFixer()
    assert sf.fix('stir') == 'stir'
    assert sf.fix('whiskk') == 'whisk'
    assert sf.fix('whiskk') == 'whisk'  # cached
    assert SpellFixer(enabled=False).fix('whiskk') == 'whiskk'
