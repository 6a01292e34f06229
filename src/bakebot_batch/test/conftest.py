"""Small corpora for the batch tests: short recipe texts (no RISeC text is needed)."""
import json

import pytest

TEXTS = [
    'Preheat the oven to 180 C.', 'Soften the butter and add the sugar.', 'Mix the flour with the salt.',
    'Beat the eggs until fluffy.', 'Pour the milk into the bowl and stir.', 'Fold in the chocolate chips.',
    'Bake for 15 minutes.', 'Chop the nuts and sprinkle them over the cake.', 'Whisk the cream.',
    'Grease a baking sheet.', 'Sift the flour into a bowl.', 'Add the eggs one at a time and beat well.',
]


def write_corpus(path, n, bad_line=False):
    """n recipes (two sentences each, ids r000...) as one JSONL; a blank line and optionally a broken one."""
    rows = [json.dumps({'id': f'r{i:03d}', 'text': f'{TEXTS[i % len(TEXTS)]} {TEXTS[(3 * i + 1) % len(TEXTS)]}'})
            for i in range(n)]
    rows.insert(n // 2, '')
    if bad_line:
        rows.append('{not json')
    path.write_text('\n'.join(rows) + '\n', encoding='utf-8')
    return path


@pytest.fixture(name='write_corpus')
def write_corpus_fixture():
    """The corpus writer (a fixture: test modules are not importable from each other here)."""
    return write_corpus


@pytest.fixture
def corpus(tmp_path):
    return write_corpus(tmp_path / 'corpus.jsonl', 12, bad_line=True)
