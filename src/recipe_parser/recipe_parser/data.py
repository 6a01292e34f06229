"""Plain dataclasses of a parsed recipe (no ROS, no spaCy).

``ParsedRecipeData.to_dict()`` is exactly the object ``recipe-parse --json`` prints, and
``ParsedRecipeData.from_dict()`` reads it back.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any, Dict, List, Optional

ROLE_OBJECT = 'object'
ROLE_DESTINATION = 'destination'
ROLE_SOURCE = 'source'
ROLE_TOOL = 'tool'
ROLE_DURATION = 'duration'
ROLE_TEMPERATURE = 'temperature'
ROLE_MANNER = 'manner'
ROLE_CONDITION = 'condition'
ROLE_QUANTITY = 'quantity'

ROLES = (ROLE_OBJECT, ROLE_DESTINATION, ROLE_SOURCE, ROLE_TOOL, ROLE_DURATION,
         ROLE_TEMPERATURE, ROLE_MANNER, ROLE_CONDITION, ROLE_QUANTITY)


@dataclass
class ArgumentData:
    """One argument of a verb; ``start``/``end`` are character offsets into the recipe text."""

    role: str
    text: str
    start: int
    end: int
    value: Optional[float] = None
    unit: str = ''
    resolved: List[str] = field(default_factory=list)


@dataclass
class VerbData:
    """One instruction verb in text order."""

    index: int
    sentence_index: int
    step_index: int
    surface: str
    lemma: str
    lemma_untrimmed: str
    particle: str
    start: int
    end: int
    arguments: List[ArgumentData] = field(default_factory=list)
    negated: bool = False  # "do not overmix": an instruction NOT to do it

    def args(self, role: str) -> List[ArgumentData]:
        """Return the arguments with the given role, in text order."""
        return [a for a in self.arguments if a.role == role]

    @property
    def phrase(self) -> str:
        """Return the lemma with its particle, e.g. ``'set aside'``."""
        return f'{self.lemma_untrimmed} {self.particle}' if self.particle else self.lemma_untrimmed


@dataclass
class SentenceData:
    """One instruction sentence with its character span."""

    index: int
    step_index: int
    text: str
    start: int
    end: int


@dataclass
class ParsedRecipeData:
    """The parser's result for one recipe text."""

    text: str
    ok: bool = True
    error: str = ''
    ingredients: List[str] = field(default_factory=list)
    ingredient_names: List[str] = field(default_factory=list)
    sentences: List[SentenceData] = field(default_factory=list)
    verbs: List[VerbData] = field(default_factory=list)
    parse_time_s: float = 0.0

    def to_dict(self) -> Dict[str, Any]:
        """Return the ``recipe-parse --json`` object (JSON-serialisable)."""
        return asdict(self)

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> 'ParsedRecipeData':
        """Build from a ``to_dict()`` object (unknown keys are ignored)."""
        verbs = []
        for v in d.get('verbs', []):
            args = [ArgumentData(role=a['role'], text=a['text'], start=int(a['start']),
                                 end=int(a['end']), value=a.get('value'), unit=a.get('unit', ''),
                                 resolved=list(a.get('resolved', [])))
                    for a in v.get('arguments', [])]
            verbs.append(VerbData(index=int(v['index']), sentence_index=int(v['sentence_index']),
                                  step_index=int(v['step_index']), surface=v['surface'],
                                  lemma=v['lemma'], lemma_untrimmed=v.get('lemma_untrimmed', v['lemma']),
                                  particle=v.get('particle', ''), start=int(v['start']),
                                  end=int(v['end']), arguments=args,
                                  negated=bool(v.get('negated', False))))
        sentences = [SentenceData(index=int(s['index']), step_index=int(s['step_index']),
                                  text=s['text'], start=int(s['start']), end=int(s['end']))
                     for s in d.get('sentences', [])]
        return cls(text=d.get('text', ''), ok=bool(d.get('ok', True)), error=d.get('error', ''),
                   ingredients=list(d.get('ingredients', [])),
                   ingredient_names=list(d.get('ingredient_names', [])),
                   sentences=sentences, verbs=verbs,
                   parse_time_s=float(d.get('parse_time_s', 0.0)))

    @classmethod
    def failure(cls, text: str, error: str) -> 'ParsedRecipeData':
        """Return a refused result with a clear error."""
        return cls(text=text, ok=False, error=error)
