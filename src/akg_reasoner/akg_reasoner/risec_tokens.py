"""Verb tokens of the RISeC recipes as the executive sees them: parser verb, its object, its sentence.

A token is identified by where it is (split/recipe:start-end), never by copying RISeC text: the
judged samples store the id, the lemma, the judged core and a hash of the sentence, so a sample can
be checked against the corpus (same sentence?) without shipping it.
"""
from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, List, Optional

RISEC_ENV = 'BAKEBOT_RISEC_DIR'


@dataclass(frozen=True)
class VerbToken:
    """One verb token of a recipe, with what the executive passes to the reasoner."""

    id: str           # split/recipe:start-end (character offsets in the recipe text)
    lemma: str
    particle: str
    object: str
    sentence: str

    @property
    def sentence_hash(self) -> str:
        """Short SHA-1 of the sentence (whitespace-normalised), to check a stored sample against the corpus."""
        return sentence_hash(self.sentence)


def sentence_hash(text: str) -> str:
    """Return the first 12 hex digits of the SHA-1 of the whitespace-normalised text."""
    return hashlib.sha1(' '.join(text.split()).encode('utf-8')).hexdigest()[:12]


def risec_dir(explicit: Optional[Path] = None) -> Path:
    """Return the RISeC folder from the flag or $BAKEBOT_RISEC_DIR (raises FileNotFoundError)."""
    path = explicit or (Path(os.environ[RISEC_ENV]) if os.environ.get(RISEC_ENV) else None)
    if path is None:
        raise FileNotFoundError(f'RISeC folder not given: pass --risec DIR or set {RISEC_ENV}')
    if not path.is_dir():
        raise FileNotFoundError(f'RISeC folder {path} does not exist')
    return path


def recipe_files(root: Path) -> List[Path]:
    """Return the recipe texts (*.txt of train/ and dev/, sorted)."""
    return sorted(p for p in root.rglob('*.txt') if p.parent.name in ('train', 'dev', 'test'))


def tokens_of(root: Path, parser=None, progress=None) -> Iterator[VerbToken]:
    """Parse every recipe with recipe_parser and yield its verb tokens."""
    if parser is None:
        from recipe_parser import RecipeParser
        parser = RecipeParser()
    files = recipe_files(root)
    for f in (progress(files) if progress else files):
        text = f.read_text(encoding='utf-8', errors='replace')
        d = parser.parse(text).to_dict()
        sents = {int(s.get('index', i)): s.get('text', '') for i, s in enumerate(d.get('sentences', []))}
        rid = f'{f.parent.name}/{f.stem}'
        for v in d.get('verbs', []):
            obj = next((a.get('text', '') for a in v.get('arguments', []) if a.get('role') == 'object'), '')
            yield VerbToken(f"{rid}:{v.get('start')}-{v.get('end')}", str(v.get('lemma') or ''),
                            str(v.get('particle') or ''), obj, sents.get(int(v.get('sentence_index', -1)), ''))
