"""Reader for RISeC-format brat corpora (``NAME.txt`` + ``NAME.ann``), no spaCy."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Tuple

# RISeC relation (and entity type) -> our ActionArgument role; None = not scored.
IGNORED_RELATIONS = frozenset({'ArgM_PRP', 'Arg2_PRD', 'Arg3_PRD', 'Arg0_PAG', 'TODO',
                               'Simultaneous', 'Next', 'Arg2_PPT'})


@dataclass
class Entity:
    """A brat text-bound annotation."""

    id: str
    type: str
    start: int
    end: int
    text: str


@dataclass
class Relation:
    """A brat relation between two entities."""

    id: str
    type: str
    arg1: str
    arg2: str


@dataclass
class GoldArg:
    """A gold argument of an action."""

    role: Optional[str]  # None: annotated but not scored (e.g. Arg2_PPT, purpose clauses)
    relation: str
    start: int
    end: int
    text: str


@dataclass
class GoldVerb:
    """A gold action (AC) with its arguments."""

    start: int
    end: int
    text: str
    args: List[GoldArg] = field(default_factory=list)


@dataclass
class BratDoc:
    """One annotated recipe."""

    name: str
    text: str
    entities: Dict[str, Entity]
    relations: List[Relation]

    def gold_verbs(self) -> List[GoldVerb]:
        """Return the AC annotations in text order, with their scored arguments."""
        verbs: Dict[str, GoldVerb] = {}
        for e in self.entities.values():
            if e.type == 'AC':
                verbs[e.id] = GoldVerb(e.start, e.end, e.text)
        for r in self.relations:
            if r.arg1 not in verbs or r.arg2 not in self.entities:
                continue
            tgt = self.entities[r.arg2]
            if tgt.type == 'AC' or r.type.endswith(('_X', '_Z')):
                continue  # implicit (zero-anaphora) arguments pointing at another action
            verbs[r.arg1].args.append(GoldArg(role_of(r.type, tgt.type), r.type, tgt.start,
                                              tgt.end, tgt.text))
        return sorted(verbs.values(), key=lambda v: v.start)


def role_of(relation: str, entity_type: str) -> Optional[str]:
    """Map a RISeC relation and its target's entity type to one of our roles (or None)."""
    if relation in IGNORED_RELATIONS:
        return None
    if entity_type == 'TEMPERATURE':
        return 'temperature'
    if entity_type == 'DUR':
        return 'duration'
    if entity_type == 'CONDITION_CLAUSE':
        return 'condition'
    if entity_type == 'PURPOSE_CLAUSE':
        return None
    if relation == 'Arg1_PPT':
        return 'object'
    if relation in ('Arg1_GOL', 'Arg2_GOL', 'Arg3_GOL', 'Arg4_GOL', 'ArgM_LOC'):
        return 'destination'
    if relation == 'Arg2_DIR':
        return 'source'
    if relation == 'ArgM_MEANS':
        return 'tool'
    if relation == 'ArgM_MNR':
        return 'manner'
    return None


def _span(spec: str) -> Tuple[str, int, int]:
    parts = spec.split(' ', 1)
    etype, rest = parts[0], parts[1] if len(parts) > 1 else ''
    nums = [int(x) for chunk in rest.split(';') for x in chunk.split()]
    return etype, min(nums), max(nums)


def read_doc(txt_path: Path) -> BratDoc:
    """Read ``X.txt`` and its ``X.ann``."""
    text = txt_path.read_text(encoding='utf-8')
    ann = txt_path.with_suffix('.ann')
    entities: Dict[str, Entity] = {}
    relations: List[Relation] = []
    if ann.exists():
        for line in ann.read_text(encoding='utf-8').splitlines():
            cols = line.split('\t')
            if not cols or not cols[0]:
                continue
            if cols[0].startswith('T') and len(cols) >= 2:
                etype, s, e = _span(cols[1])
                entities[cols[0]] = Entity(cols[0], etype, s, e, text[s:e])
            elif cols[0].startswith('R') and len(cols) >= 2:
                p = cols[1].split()
                if len(p) >= 3:
                    relations.append(Relation(cols[0], p[0], p[1].split(':', 1)[1],
                                              p[2].split(':', 1)[1]))
    return BratDoc(txt_path.stem, text, entities, relations)


def read_corpus(directory) -> List[BratDoc]:
    """Read every ``*.txt`` with an ``.ann`` in ``directory`` (sorted by name)."""
    d = Path(directory)
    if not d.is_dir():
        raise FileNotFoundError(f'not a directory: {d}')
    return [read_doc(p) for p in sorted(d.glob('*.txt')) if p.with_suffix('.ann').exists()]
