"""Grounding: a sentence's parsed verbs become candidate plans, each argument tied to the kitchen.

Every verb of a sentence gets a *frame*: its family (what the kitchen can do with it: from its AKG
action group, `data/verb_families.yaml`), the ingredients its arguments name (directly or through a
group reference: "the dry ingredients", "everything", "the batter"), where it puts things (the
working vessel, the oven vessel, the oven) and its numbers.  `candidates(ctx, state)` compiles the
frames into action sequences in the kitchen's state; where the reading of a verb is uncertain (an
AKG match that is not direct, a verb with two readings) each reading is a separate candidate, and
the log-linear model chooses (BakeBot's reward over candidate state sequences).  A verb that the
kitchen cannot do becomes a `human` step with the reason; it is never replaced by a primitive.
"""
from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable, Sequence

import yaml

from . import features as F
from . import kitchen as K

FAMILIES_FILE = Path(__file__).resolve().parent / 'data' / 'verb_families.yaml'
ROBOT_FAMILIES = frozenset('''pour mix scrape place spread sprinkle reserve remove preheat bake cool
refrigerate wait grease drain peel core cut slice dice halve quarter julienne'''.split())
MAX_CANDIDATES = 24
#: Families of operations on an ingredient in its own bowl; coordinated ones share one object.
SHARES_OBJECT = frozenset('peel core cut slice dice halve quarter julienne drain'.split())


@dataclass(frozen=True)
class Sense:
    """What the AKG says of a verb: action core, action group and how it matched."""

    core: str | None = None
    group: str | None = None
    match: str = 'none'        # direct | synonym | similarity | prefix | llm | none

    @staticmethod
    def of(value: Any) -> 'Sense':
        """Accept a Sense, a reasoner Resolution-like object, a dict, a core string or None."""
        if value is None:
            return Sense()
        if isinstance(value, Sense):
            return value
        if isinstance(value, str):
            return Sense(value or None, None, 'direct' if value else 'none')
        get = value.get if isinstance(value, dict) else (lambda k, d=None: getattr(value, k, d))
        core = get('action_core') or get('core') or None
        if get('matched', True) is False or get('ok', True) is False:
            core = None
        kind = str(get('match_kind') or get('match') or ('direct' if core else 'none'))
        return Sense(core, (get('action_group') or get('group') or None) if core else None,
                     kind if core else 'none')


@lru_cache(maxsize=4)
def load_families(path: str = str(FAMILIES_FILE)) -> tuple[dict[str, str], dict[str, str]]:
    """(AKG group -> family, verb lemma -> family) from the data file."""
    data = yaml.safe_load(Path(path).read_text())
    return dict(data.get('groups') or {}), dict(data.get('lemmas') or {})


# --- words that tell where things go and what a phrase refers to ------------------------------------

OVEN_VESSEL = re.compile(r'\b(pans?|sheets?|trays?|tins?|(?:baking|casserole|pie|souffle|gratin|'
                         r'serving|shallow|ovenproof|oven-proof) dish(?:es)?|dish(?:es)?|casseroles?|'
                         r'cups|muffin|ramekins?|(?:pie|baking|pizza|tart|quiche) plates?|molds?|moulds?|loaf|crust|shells?|'
                         r'cases|liners|jelly ?roll)\b', re.I)
WORK_VESSEL = re.compile(r'\b(bowls?|pots?|saucepans?|skillets?|blender|processor|mixer|jars?|'
                         r'pitchers?|glass(?:es)?|shaker|container|dutch oven|wok|stockpot|kettle)\b',
                         re.I)
OVEN = re.compile(r'\boven\b', re.I)
#: Places that are neither of the robot's vessels nor its oven: serving ware, the grill, other appliances,
#: bags, food itself ("the center of each crepe"): putting something there is done by a person.
ELSEWHERE = re.compile(r'\b(serving (?:plates?|platters?|dish(?:es)?|bowls?)|platters?|(?:dinner |individual )?'
                       r'plates?|grill|grates?|slow cooker|crock ?pot|(?:deep )?fryer|(?:fryer |drain )?basket|'
                       r'hot oil|(?:plastic |resealable |freezer |oven |zip\w* )?bags?|measuring cup|food mill|'
                       r'sieve|strainer|colander|glasses|mugs|(?:wire |cooling )?racks?|each (?:\w+ ){0,2}(?:crepe|tortilla|roll|ball|'
                       r'breast|slice|piece|square|cookie|cake|tart|shell|cup)s?)\b', re.I)
#: Verbs that grease the oven vessel when it is their object ("Butter a round cake tin").
GREASES = frozenset(['butter', 'oil', 'brush', 'spray', 'cover', 'line', 'coat', 'grease', 'rub'])
NOT_GREASE = re.compile(r'\bwith (?:the |a |some )?(?:pastry|dough|crust|pie crust|batter|mixture)\b', re.I)
#: Verbs that change the oven's temperature when their object is the heat or the oven.
OVEN_SET = frozenset(['reduce', 'lower', 'increase', 'raise', 'turn', 'turn down', 'turn up', 'adjust', 'set',
                      'drop'])
#: What a helper verb ("let", "leave", "allow") does when the parser found no verb after it.
AUX_RESULT = [(re.compile(r'\b(cool|cooled|cooling)\b', re.I), 'cool'),
              (re.compile(r'\b(chill|chilled|set in the (?:fridge|refrigerator)|freeze|frozen)\b', re.I),
               'refrigerate'),
              (re.compile(r'\b(rise|stand|rest|sit|soak|proof|prove|marinate)\b', re.I), 'wait')]
#: A sentence that describes rather than instructs ("It should come out clean.", "The dough will be sticky.")
DESCRIPTIVE = re.compile(r'\b(should|will|would|can|could|may|might|must|is|are|was|were)\b', re.I)
#: Shaping the food rather than an ingredient step ("Make a well in the center", "Cut slits in the pastry").
MAKES_A_HOLE = re.compile(r'^\s*(?:a |an |some |several |\w+ )?(?:small |deep |shallow )?'
                          r'(well|hole|slits?|indentation|depression|vents?|holes)\b', re.I)
#: Words that open a clause before the verb ("Once cool, sprinkle ...", "When cool sprinkle ...").
SUBORDINATORS = frozenset(['once', 'when', 'after', 'if', 'while', 'as', 'before', 'meanwhile', 'then', 'next',
                           'finally', 'first'])
#: Verbs of keeping food (in the fridge too): a person's job, not a chill step of the recipe.
KEEPS = frozenset(['store', 'keep', 'serve', 'refrigerate leftovers'])
#: Words the tagger sometimes reads as verbs inside a noun phrase ("a loaf pan", "sour cream").
NOT_VERBS = frozenset(['pan', 'tin', 'sheet', 'dish', 'once', 'tray'])
#: Participles the tagger reads as verbs that only ever describe a food ("ground black pepper").
ADJECTIVE_SURFACES = frozenset(['ground'])
#: First words of a sentence that describes rather than asks, when the parser found no verb in it.
PRONOUN_SUBJECTS = frozenset(['there', 'this', 'these', 'that', 'those', 'it', 'they', 'its'])
NOUN_ENDING = re.compile(r'(?:ment|tion|ness|ity)s?$')
#: Verbs that take another verb's infinitive as their object, not as a purpose ("continue to stir").
CATENATIVES = frozenset(['continue', 'begin', 'start', 'try', 'remember', 'need', 'want', 'use', 'be', 'allow',
                         'let', 'help', 'make', 'take care'])
#: Liquids no ingredient operation acts on ("soak in water, then drain": the almonds are drained).
PLAIN_LIQUID = re.compile(r'^(?:\w+_)*(water|broth|stock|milk|oil|wine|vinegar)$')
#: Operations on an ingredient the tagger misses inside a coordination ("Peel, core and quarter the pears").
COORDINATED_OP = re.compile(r'\b(peel|core|pit|seed|slice|dice|halve|quarter|chop|mince|drain|rinse)\b'
                            r'(?=\s*(?:,|\band\b))', re.I)
ENOUGH_TO_COVER = re.compile(r'\b(?:enough|water|liquid|broth)\b(?:\s+\w+){0,3}\s+to\s+cover$', re.I)
BOARD = re.compile(r'\b(?:cutting|chopping|carving) board\b', re.I)
FRIDGE = re.compile(r'\b(refrigerator|fridge|freezer|icebox)\b', re.I)
CUT_RESULT = [(re.compile(r'\b(in|into) (half|halves)\b', re.I), 'halve'),
              (re.compile(r'\b(in|into) quarters\b', re.I), 'quarter'),
              (re.compile(r'\binto (\w+ )?(cubes|dice)\b', re.I), 'dice'),
              (re.compile(r'\binto (\w+ )?(strips|matchsticks|sticks)\b', re.I), 'julienne'),
              (re.compile(r'\binto (\w+ )?(slices|rounds)\b', re.I), 'slice')]
PARTICLE = re.compile(r'\s*(in|down)\b', re.I)
ASIDE = re.compile(r'\baside\b', re.I)
REF_ALL = re.compile(r'\b(all (?:of )?(?:the )?(?:remaining )?ingredients|everything|the rest|'
                     r'(?:the )?remaining ingredients|rest of (?:the )?ingredients|'
                     r'all remaining|other ingredients)\b', re.I)
REF_FIRST = re.compile(r'\b(?:the )?first (\d+|two|three|four|five|six|seven|eight|nine|ten) ingredients\b', re.I)
NUMBER_WORDS = {w: i for i, w in enumerate('zero one two three four five six seven eight nine ten'.split())}
#: Where a verb's clause ends ("11-in. baking dish" keeps its abbreviation).
CLAUSE_END = re.compile(r'[;,]|\.(?=\s+[A-Z]|\s*$)| and | then ')
REF_DRY = re.compile(r'\bdry ingredients\b', re.I)
REF_WET = re.compile(r'\b(wet|liquid) ingredients\b', re.I)
REF_BOWL = re.compile(r'\b(mixture|batter|dough|sauce|filling|mix|paste|it|them|this|contents)\b', re.I)
PRODUCT_AFTER = re.compile(r'^\s*[-\s]*(mixture|batter|dough|mix|paste|sauce|filling|crust|'
                           r'layer|topping|glaze|syrup|dressing|marinade|liquid)\b', re.I)
#: Verbs that, with "oven" as their object, switch it on ("Heat oven to 325 degrees").
OVEN_ON = frozenset(['heat', 'warm', 'set', 'turn on', 'turn', 'switch on', 'light'])
NOT_AN_ACTION = re.compile(r'^\s*(?:(makes?|yields?|serves?|servings?|enjoy)\b|(notes?|tips?|variations?)\s*:)',
                           re.I)


@dataclass
class Frame:
    """One verb of a sentence, grounded to the kitchen."""

    verb: dict
    lemma: str
    family: str
    readings: tuple[str, ...]           # alternatives, the first is the default
    sense: Sense
    ingredients: list[str] = field(default_factory=list)   # named, in text order
    refs: list[str] = field(default_factory=list)          # 'all' | 'dry' | 'wet' | 'bowl' | 'first<N>'
    dest: str = ''                     # 'oven_vessel' | 'work_vessel' | 'oven' | 'fridge' | 'aside' | 'board' | 'elsewhere' | ''
    over: bool = False                 # "over/onto/on top of" something: what moves lands on food
    excluded: list[str] = field(default_factory=list)      # "all ingredients except the raspberries"
    has_object: bool = False           # the parser gave it an object, a destination or a source
    duration_s: float | None = None
    temperature_c: float | None = None

    @property
    def index(self) -> int | None:
        return int(self.verb['index']) if 'index' in self.verb else None


def verb_lemma(verb: dict) -> str:
    """Untrimmed lowercase lemma, with the particle ("set aside") when the verb has one."""
    lemma = str(verb.get('lemma_untrimmed') or verb.get('lemma') or '').lower().strip()
    particle = str(verb.get('particle') or '').lower().strip()
    return f'{lemma} {particle}' if particle else lemma


def family_of(verb: dict, sense: Sense, families: tuple[dict, dict] | None = None) -> tuple[str, tuple[str, ...]]:
    """(family, readings) of a verb: the lemma table first, then its AKG group.

    A non-direct AKG match (synonym, similarity, prefix, llm) is uncertain: the verb may also be a
    step for a person, so that reading is offered too.  An unknown verb is a `human` step.
    """
    groups, lemmas = families or load_families()
    full = verb_lemma(verb)
    base = full.split(' ')[0]
    if full in lemmas:
        fam = lemmas[full]
        return fam, (fam,)
    if base in lemmas:
        fam = lemmas[base]
        if ' ' in full and fam in ('mix', 'pour') and full.endswith(' together'):
            return 'mix', ('mix',)
        return fam, (fam,)
    if sense.core and sense.group in groups:
        fam = groups[sense.group]
        if sense.match in ('direct',):
            return fam, (fam,)
        return fam, ((fam, 'human') if fam != 'human' else ('human',))
    return 'human', ('human',)


def _arg_spans(verb: dict, ctx_start: int, roles: Sequence[str] | None = None) -> list[tuple[int, int, str, str]]:
    out = []
    for arg in verb.get('arguments') or []:
        role = str(arg.get('role') or '')
        if roles is not None and role not in roles:
            continue
        a, b = int(arg.get('start', -1)), int(arg.get('end', -1))
        if a < 0 or b <= a:
            continue
        out.append((a - ctx_start, b - ctx_start, role, str(arg.get('text') or '')))
    return out


def _closer_verb_holds(verbs: Sequence[dict], k: int, at: int, ctx_start: int) -> bool:
    """A later verb, between verb k and the mention at `at`, holds the mention as an argument too: the
    parser shared the object over coordinated verbs ("Drain, and mash with butter and milk"), and it is
    the closer verb's."""
    for v in verbs[k + 1:]:
        if int(v.get('start', 0)) - ctx_start <= at and any(
                a <= at < b for a, b, role, _ in _arg_spans(v, ctx_start)
                if role not in ('condition', 'manner', 'purpose', 'temperature', 'duration')):
            return True
    return False


def _direct_object_of_next(ctx: F.SentenceContext, frame: 'Frame', nxt: 'Frame', mentions) -> bool:
    """The next verb follows with only "and" or a comma between, and its food is its direct object
    ("Peel and devein the shrimp"), not a co-argument ("Drain, and mash with butter")."""
    text = ctx.text
    between = text[int(frame.verb.get('end', 0)) - ctx.start:int(nxt.verb.get('start', 0)) - ctx.start]
    if not re.fullmatch(r'\s*(?:,\s*)?(?:and|or)?\s*', between):
        return False
    at = min((m.start for m in mentions if m.ingredient == nxt.ingredients[0]), default=None)
    if at is None:
        return False
    lead = text[int(nxt.verb.get('end', 0)) - ctx.start:at]
    return not re.search(r'\b(with|in|into|to|onto|over|on)\b', lead, re.I)


def _last_verb_before(frames: Sequence['Frame'], at: int, ctx_start: int) -> int:
    """Where the last verb before sentence offset `at` starts (-1: none)."""
    starts = [int(f.verb.get('start', 0)) - ctx_start for f in frames]
    return max([x for x in starts if x < at], default=-1)


def _has_role(verb: dict, role: str) -> bool:
    return any(str(a.get('role') or '') == role for a in verb.get('arguments') or [])


def _dest_kind(text: str) -> str:
    if BOARD.search(text):
        return 'board'                         # "set aside on the cutting board": there, not the table
    if ASIDE.search(text):
        return 'aside'
    if FRIDGE.search(text):
        return 'fridge'
    if ELSEWHERE.search(text) and not re.search(r'\b(?:baking|cookie|oven|casserole|pie|muffin) ', text, re.I):
        return 'elsewhere'
    if OVEN_VESSEL.search(text):
        return 'oven_vessel'
    if OVEN.search(text) and not WORK_VESSEL.search(text):
        return 'oven'
    if WORK_VESSEL.search(text):
        return 'work_vessel'
    return ''


def build_frames(ctx: F.SentenceContext, sense_of: Callable[[dict], Sense] | None = None,
                 families: tuple[dict, dict] | None = None) -> list[Frame]:
    """Ground the sentence's verbs (negated ones are dropped: "do not overmix")."""
    text = ctx.text
    kept = [v for v in ctx.verbs if not _not_a_verb(v, ctx)]
    if not kept:
        kept = _leading_verb(ctx, families)
    baking = _continued_bake(ctx, kept)
    kept = [v for v in kept if int(v.get('start', -1)) not in {int(b['start']) for b in baking}]
    verbs = sorted([v for v in kept if not v.get('negated')] + _coordinated_ops(ctx, kept) +
                   _missed_greasing(ctx, kept) + baking, key=lambda v: int(v.get('start', 0)))
    # ingredient mentions that name an intermediate product ("the flour mixture") are the bowl
    mentions = [m for m in ctx.mentions if not PRODUCT_AFTER.match(text[m.end:])]
    frames: list[Frame] = []
    claimed: set[str] = set()
    places: list[tuple[int, int]] = []         # destinations that hold a food, not an ingredient added
    for k, verb in enumerate(verbs):
        sense = sense_of(verb) if sense_of else Sense()
        after = CLAUSE_END.split(text[int(verb.get('end', 0)) - ctx.start:])[0]
        m = re.search(r'\b(together|aside)\b', after, re.I)
        if not verb.get('particle') and m:
            verb = dict(verb, particle=m.group(1).lower())
        elif not verb.get('particle') and PARTICLE.match(after) and \
                verb_lemma(verb) + ' ' + PARTICLE.match(after).group(1).lower() in (families or load_families())[1]:
            # "Rub in the butter", "Work in the flour", "Scrape down the bowl"
            verb = dict(verb, particle=PARTICLE.match(after).group(1).lower())
        if re.search(r'\boven\b', after, re.I) and verb_lemma(verb) in OVEN_ON or \
                verb_lemma(verb) in OVEN_SET and re.search(r'\b(heat|oven|temperature)\b', after, re.I) and \
                (_value(verb, 'temperature') is not None or F.temperatures_c(after)):
            verb = dict(verb, lemma_untrimmed='preheat', particle='')
        fam, readings = family_of(verb, sense, families)
        if re.match(r'[\s-]*fry\b', after, re.I) or \
                verb_lemma(verb) in ('make', 'cut') and MAKES_A_HOLE.search(after):
            fam, readings = 'human', ('human',)              # "stir fry", "make a well", "cut slits"
        if fam == 'pour' and readings == ('pour',):
            readings = ('pour', 'mix')       # "Add cornflakes last." may close the mixing (Fig. 4)
        if fam == 'cut':
            fam = next((op for rx, op in CUT_RESULT if rx.search(after)), fam)
            readings = (fam,) + tuple(r for r in readings if r != 'cut')
        spans = _arg_spans(verb, ctx.start)
        obj_spans = [(a, b) for a, b, role, _ in spans if role not in ('condition', 'manner', 'purpose',
                                                                       'temperature', 'duration')]
        frame = Frame(verb, verb_lemma(verb), fam, readings, sense)
        if REF_BOWL.search(' '.join(t for _, _, role, t in spans if role == 'object')):
            # "Turn the filling into the pastry lined pan": with the bowl's contents as the object, a food
            # that only describes the vessel they go into is not added ("into the pie shell" still is)
            lining = [(m.start, m.end) for m in mentions for a, b, role, _ in spans
                      if role in ('destination', 'location') and a <= m.start < b and
                      re.match(r'[\s-]*(?:\w+[\s-]+){0,2}?' + OVEN_VESSEL.pattern, text[m.end:b], re.I)]
            places += lining
        for m in mentions:
            if any(a <= m.start < b for a, b in obj_spans) and m.ingredient not in claimed and \
                    not any(a <= m.start < b for a, b in places) and \
                    not _closer_verb_holds(verbs, k, m.start, ctx.start):
                frame.ingredients.append(m.ingredient)
                claimed.add(m.ingredient)
        if fam == 'sprinkle' and re.search(r'\bwith\b', after, re.I):
            # "Top the salmon with onion": what comes before "with" is the food, not the topping
            cut_at = int(verb.get('end', 0)) - ctx.start + re.search(r'\bwith\b', after, re.I).start()
            frame.ingredients = [x for x in frame.ingredients
                                 if all(m.start >= cut_at for m in mentions if m.ingredient == x)]
        if fam == 'cut' and len(frame.ingredients) > 1 and re.search(r'\binto\b', after, re.I):
            frame.readings = ('mix', 'cut')       # "cut the butter into the flour"
        arg_text = ' '.join(t for _, _, role, t in spans if role not in ('condition',))
        dest_text = ' '.join(t for _, _, role, t in spans if role in ('destination', 'location', 'source'))
        where = re.search(r'\b(?:into|onto|in|on|to|among|between|over)\b(.*)', after, re.I)
        frame.dest = _dest_kind(dest_text) or _dest_kind(after if FRIDGE.search(after) else '') or \
            ('aside' if fam == 'reserve' else '') or (_dest_kind(where.group(1)) if where else '')
        if not frame.dest and re.search(r'\b(?:over|into|onto|to) (?:the )?(?:\w+ )?(?:mixture|batter|dough)\b', after, re.I):
            frame.dest = 'mixture'             # "Pour over the chicken mixture": into what the bowl holds
        frame.has_object = bool(obj_spans)
        if frame.dest == 'fridge' and fam in ('place', 'wait', 'human') and \
                frame.lemma.split(' ')[0] not in KEEPS:
            frame.family, frame.readings = 'refrigerate', ('refrigerate',)
        first = REF_FIRST.search(arg_text)
        if first:                              # "combine the first five ingredients"
            n = first.group(1).lower()
            frame.refs.append(f'first{int(n) if n.isdigit() else NUMBER_WORDS[n]}')
        if REF_DRY.search(arg_text):
            frame.refs.append('dry')
        if REF_WET.search(arg_text):
            frame.refs.append('wet')
        if REF_ALL.search(arg_text):
            frame.refs.append('all')
            but = re.search(r'\b(?:except|but|other than|apart from)\b', text[int(verb.get('end', 0)) - ctx.start:])
            if but:                            # "Combine all ingredients except the raspberries."
                cut_at = int(verb.get('end', 0)) - ctx.start + but.start()
                frame.excluded = [m.ingredient for m in mentions if m.start >= cut_at]
                frame.ingredients = [x for x in frame.ingredients if x not in frame.excluded]
        obj_text = ' '.join(t for _, _, role, t in spans if role == 'object')
        if REF_BOWL.search(obj_text) and not frame.refs:
            frame.refs.append('bowl')
        frame.over = bool(re.search(r'\b(over|onto|on top)\b', after, re.I))
        if frame.family == 'scrape' and re.search(r'\bsides?\b', obj_text, re.I):
            frame.family, frame.readings = 'human', ('human',)   # "scrape the sides of the bowl"
        if frame.lemma in ('arrange', 'lay') and not frame.dest and not frame.over and \
                not re.search(r'\baround\b', after, re.I):
            frame.family, frame.readings = 'human', ('human',)   # "Arrange the sliced turkey on one side"
        _refine_reading(frame, _dest_kind(obj_text) or _dest_kind(dest_text), after)
        if frame.over and frame.family in ('pour', 'sprinkle') and not frame.dest and 'onto' not in frame.readings:
            frame.readings = frame.readings + ('onto',)   # "Scatter the crumble over the apples"
        frame.duration_s = _value(verb, 'duration')
        frame.temperature_c = _value(verb, 'temperature')
        if frame.family == 'wait' and frame.duration_s is None and UNTIL_COOL.search(after):
            frame.readings = frame.readings + ('cool',)    # "let stand until cold": a cooling step
        frames.append(frame)
    # mentions no verb argument holds go to the closest verb before them that takes ingredients;
    # a mention inside a condition or manner ("beat to a cream") is nobody's ingredient
    no_object = [(a, b) for v in verbs for a, b, role, _ in _arg_spans(v, ctx.start)
                 if role in ('condition', 'manner', 'purpose')] + places
    excluded = {x for f in frames for x in f.excluded}
    for m in mentions:
        if m.ingredient in claimed or m.ingredient in excluded or any(a <= m.start < b for a, b in no_object):
            continue
        owner = None
        for frame in frames:
            if int(frame.verb.get('start', 0)) - ctx.start <= m.start:
                owner = frame
        if owner is None and frames:
            owner = frames[0]
        if owner is not None:
            owner.ingredients.append(m.ingredient)
            claimed.add(m.ingredient)
    # coordinated operations share their object ("Peel, core and slice the apples")
    for i, frame in enumerate(frames):
        if frame.family in SHARES_OBJECT and not frame.ingredients and set(frame.refs) <= {'bowl'}:
            for j in sorted(range(len(frames)), key=lambda j: (abs(j - i), -j)):
                if j != i and frames[j].family in SHARES_OBJECT and frames[j].ingredients:
                    frame.ingredients = list(frames[j].ingredients)
                    break
            else:
                if i + 1 < len(frames) and frames[i + 1].ingredients and \
                        _direct_object_of_next(ctx, frame, frames[i + 1], mentions):
                    frame.ingredients = list(frames[i + 1].ingredients)   # "Peel and devein the shrimp"
    # "Cook and stir the garlic": the person cooks, the robot stirs what was named
    for a, b in zip(frames, frames[1:]):
        between = text[int(a.verb.get('end', 0)) - ctx.start:int(b.verb.get('start', 0)) - ctx.start]
        pronoun = re.match(r'\s*(it|them)\b', text[int(b.verb.get('end', 0)) - ctx.start:], re.I)
        if a.family == 'human' and a.ingredients and not b.ingredients and \
                (b.family in ('mix', 'pour') or b.family in SHARES_OBJECT) and \
                (re.fullmatch(r'\s*(?:,\s*)?and\s*', between) or pronoun and (b.family in ('pour', 'place') or b.family in SHARES_OBJECT)):
            b.ingredients = list(a.ingredients)    # "Melt the butter, and add it", "Wash and cut the potatoes"
            b.refs = [r for r in b.refs if r != 'bowl']
    # "Turn the dough onto a floured surface and pat it out": after a person's step the food may have
    # left the bowl, so spreading it may be the person's too
    for a, b in zip(frames, frames[1:]):
        if a.family == 'human' and b.family == 'spread':
            b.readings = ('human', 'spread')
    # "let cool", "allow to stand": the helper verb gives nothing when another verb follows
    for i, frame in enumerate(frames):
        if frame.family == 'aux':
            if i + 1 < len(frames):
                frame.family, frame.readings = 'none', ('none',)
            else:
                rest = text[int(frame.verb.get('end', 0)) - ctx.start:]
                fam = next((f for rx, f in AUX_RESULT if rx.search(rest)), 'wait')
                frame.family, frame.readings = fam, (fam,)
    # "stir into the molasses mixture to form a dough", "shake to coat": the purpose names what the verb
    # before it achieves, not a step of its own; "Prepare the salad by tossing ...": the means is the step
    for prev, frame in zip(frames, frames[1:]):
        before = text[:int(frame.verb.get('start', 0)) - ctx.start]
        if re.search(r'\bto\s+$', before) and frame.family in ('human', 'mix') and not frame.ingredients and \
                prev.lemma.split(' ')[0] not in CATENATIVES and prev.family not in ('aux', 'none') and \
                (frame.family == 'human' or prev.family != 'human'):      # "Pulse to mix": the mix is the step
            frame.family, frame.readings = 'none', ('none',)
        if re.search(r'\bby\s+$', before) and prev.family == 'human' and not prev.ingredients:
            prev.family, prev.readings = 'none', ('none',)
    # "Remove the chicken and set aside", "Drain and set aside": what is set aside is that food, not the bowl
    for a, b in zip(frames, frames[1:]):
        if (b.family == 'reserve' or b.dest == 'aside') and not b.ingredients and \
                (a.family in ('human', 'remove') and (a.has_object or a.ingredients) or a.family in SHARES_OBJECT):
            b.family, b.readings = 'none', ('none',)
    # "set aside to soak for 5 minutes": the purpose is a wait of its own
    soak = re.search(r'\b(?:to |let (?:the |it |them )?(?:\w+ ){0,2})(soak|stand|rest|rise)\b', text, re.I)
    if soak and ctx.duration_s and not any(f.family == 'wait' for f in frames):
        at = ctx.start + soak.start(1)
        verb = {'index': -1, 'lemma': soak.group(1).lower(), 'start': at, 'end': at + len(soak.group(1)),
                'synthesized': True}
        frames.append(Frame(verb, verb['lemma'], 'wait', ('wait',), Sense()))
        frames.sort(key=lambda f: int(f.verb.get('start', 0)))
    # "remove to a rack to cool", "set aside to cool": the purpose is a step of its own
    purpose = ([None] + list(re.finditer(r'\bto (cool|chill)\b', text, re.I)))[-1]
    if purpose and not any(f.family in ('cool', 'refrigerate') and int(f.verb.get('start', 0)) - ctx.start
                           >= _last_verb_before(frames, purpose.start(), ctx.start) for f in frames):
        # none, or only one before the verb whose purpose this is ("cool in the pan 10 minutes, then turn
        # out onto a rack to cool completely")
        fam = 'cool' if purpose.group(1).lower() == 'cool' else 'refrigerate'
        at = ctx.start + purpose.start(1)
        verb = {'index': -1, 'lemma': purpose.group(1).lower(), 'start': at, 'end': at + len(purpose.group(1)),
                'synthesized': True}
        frames.append(Frame(verb, verb['lemma'], fam, (fam,), Sense()))
        frames.sort(key=lambda f: int(f.verb.get('start', 0)))
    # the sentence's numbers go to the verb that uses them when the parser left them unattached
    for frame in frames:
        if frame.family == 'bake' and frame.duration_s is None and frame.verb.get('synthesized'):
            later = F.durations_s(text[int(frame.verb.get('end', 0)) - ctx.start:])
            if later and not VAGUE.search(text):
                frame.duration_s = later[0][0]      # "... and continue cooking ..., about 20 minutes"
        if frame.family in ('bake', 'wait', 'cool', 'refrigerate'):
            if frame.duration_s is None and not VAGUE.search(text) and \
                    sum(f.family in ('bake', 'wait', 'cool', 'refrigerate') for f in frames) == 1:
                frame.duration_s = ctx.duration_s
        if frame.family in ('bake', 'preheat') and frame.temperature_c is None:
            # "Reduce heat to 300 F (150 C) and continue baking": the preheat's own reading, not the C value
            set_to = [f.temperature_c for f in frames if f.family == 'preheat' and f.temperature_c is not None]
            frame.temperature_c = set_to[0] if set_to and frame.family == 'bake' else ctx.temperature_c
    return frames


def _not_a_verb(verb: dict, ctx: F.SentenceContext) -> bool:
    """A tagger slip: a noun inside a phrase ("a loaf pan") or a word of an ingredient ("sour cream")."""
    at = int(verb.get('start', 0)) - ctx.start
    if at > 0 and verb_lemma(verb) in NOT_VERBS:
        return True
    if str(verb.get('surface') or '').lower() in ADJECTIVE_SURFACES and \
            any(m.start > at and not ctx.text[at + len(str(verb['surface'])):m.start].strip() for m in ctx.mentions):
        return True                            # "add garlic powder and ground black pepper"
    if at > 0 and ENOUGH_TO_COVER.search(ctx.text[:at + len(str(verb.get('surface') or ''))]):
        return True                            # "in a pot with enough water to cover": an amount, not a step
    return at > 0 and any(m.start <= at < m.end for m in ctx.mentions)


def _synthesized(ctx: F.SentenceContext, word: str, start: int, with_rest: bool) -> dict:
    a, b = ctx.start + start, ctx.start + start + len(word)
    rest = ctx.text[start + len(word):].strip() if with_rest else ''
    return {'index': -1, 'lemma': word.lower(), 'lemma_untrimmed': word.lower(), 'surface': word, 'start': a,
            'end': b, 'sentence_index': ctx.source_index, 'synthesized': True,
            'arguments': [{'role': 'object', 'text': rest, 'start': b + 1, 'end': ctx.start + len(ctx.text)}]
            if rest else []}


def _leading_verb(ctx: F.SentenceContext, families: tuple[dict, dict] | None = None) -> list[dict]:
    """The parser found no verb: read the first word as the imperative verb ("Blorp the flour.").

    Only when the sentence starts with a word that is not an ingredient, a number or a yield/note
    word; its arguments are the rest of the sentence.  After a leading phrase ("In a large bowl,
    cream the butter") the first word after the comma is taken when it is a verb the kitchen knows.
    """
    m = re.match(r'\s*([A-Za-z]+)', ctx.text)
    if not m or NOT_AN_ACTION.match(ctx.text) or any(x.start == m.start(1) for x in ctx.mentions):
        return []
    word = m.group(1).lower()
    if word in PRONOUN_SUBJECTS or NOUN_ENDING.search(word):
        return []                      # "There should be no lumps.", "Arrangement of rolls will look like ..."
    if word in F.STOP or len(word) < 3 or word in SUBORDINATORS or word in NOT_VERBS:
        lemmas = (families or load_families())[1]
        lead = re.match(r'[^,;.]{0,60},\s*([A-Za-z]+)', ctx.text)
        if lead and lead.group(1).lower() in lemmas and not any(x.start == lead.start(1) for x in ctx.mentions):
            return [_synthesized(ctx, lead.group(1), lead.start(1), True)]
        if word in SUBORDINATORS:              # "Once cool sprinkle with sugar": the first verb the kitchen knows
            for w in list(re.finditer(r'[A-Za-z]+', ctx.text))[1:8]:
                if w.group().lower() in lemmas and w.group().lower() not in ('cool', 'cooled') and \
                        not any(x.start <= w.start() < x.end for x in ctx.mentions):
                    return [_synthesized(ctx, w.group(), w.start(), True)]
        return []
    return [_synthesized(ctx, m.group(1), m.start(1), True)]


def _coordinated_ops(ctx: F.SentenceContext, verbs: Sequence[dict]) -> list[dict]:
    """Operations named in a coordination that the tagger read as nouns ("Peel, core and quarter")."""
    if not verbs:
        return []
    starts = {int(v.get('start', -1)) - ctx.start for v in verbs}
    out = []
    for m in COORDINATED_OP.finditer(ctx.text):
        before = ctx.text[:m.start()].rstrip().lower()
        if m.start() in starts or re.search(r'\b(the|a|an|its|their|of)$', before) or \
                any(x.start <= m.start() < x.end for x in ctx.mentions):
            continue
        if m.start() > 0 and not re.search(r'(^|[,;]|\band)$', before):
            continue
        out.append(_synthesized(ctx, m.group(1), m.start(), False))
    return out


CONTINUE_BAKING = re.compile(r'\bcontinue\s+(?:to\s+)?(bak\w*|roast\w*|cook\w*)', re.I)
CONTINUE_OTHER = re.compile(r'\bcontinue\s+(?:to\s+)?(?!bak|roast|cook|until|for|with|on|in|at|the|a\b)([a-z]{3,})', re.I)


def _continued_bake(ctx: F.SentenceContext, verbs: Sequence[dict]) -> list[dict]:
    """"continue to bake", "continue baking": the tagger often reads only "continue" (which asks
    nothing); the bake it continues is a bake step of its own, as any other continued verb is its own
    step ("Continue to boil for 5 minutes", "continue stirring").  "continue cooking" is one too when the
    sentence is baking ("Bake 30 minutes, turn the chicken, and continue cooking 20 minutes")."""
    starts = {int(v.get('start', -1)) - ctx.start: v for v in verbs}
    out = []
    for m in CONTINUE_BAKING.finditer(ctx.text):
        word = m.group(1).lower()
        if word.startswith('cook') and not any(verb_lemma(v) in ('bake', 'roast') for v in verbs):
            continue
        if m.start(1) in starts and verb_lemma(starts[m.start(1)]) in ('bake', 'roast'):
            continue
        v = _synthesized(ctx, m.group(1), m.start(1), False)
        v.update(lemma='bake', lemma_untrimmed='bake')
        out.append(v)
    lemmas = load_families()[1]
    for m in CONTINUE_OTHER.finditer(ctx.text):   # "Continue to boil for 5 minutes", "continue stirring"
        if CONTINUE_BAKING.match(m.group()) or m.start(1) in starts:
            continue
        v = _synthesized(ctx, m.group(1), m.start(1), False)
        lemma = _base_form(m.group(1).lower(), lemmas)
        v.update(lemma=lemma, lemma_untrimmed=lemma)
        out.append(v)
    return out


def _base_form(word: str, lemmas: dict) -> str:
    """'stirring' -> 'stir', 'beating' -> 'beat', 'baking' -> 'bake': the first reading the kitchen knows."""
    if not word.endswith('ing') or len(word) < 6:
        return word
    stem = word[:-3]
    for form in (stem, stem + 'e', stem[:-1] if len(stem) > 2 and stem[-1] == stem[-2] else None):
        if form and form in lemmas:
            return form
    return stem


def _missed_greasing(ctx: F.SentenceContext, verbs: Sequence[dict]) -> list[dict]:
    """A greasing verb the tagger read as a noun after "and" ("Preheat the oven and butter a loaf pan")."""
    starts = {int(v.get('start', -1)) - ctx.start for v in verbs}
    out = []
    for m in re.finditer(r'(?:\band\s+|[.;)]\s+)(butter|grease|line|oil|spray)\s+(?=(?:a|an|the|two|one|\d)\b)',
                         ctx.text, re.I):
        rest = re.split(r'[;.]', ctx.text[m.end():])[0]
        if m.start(1) not in starts and _dest_kind(rest) == 'oven_vessel':
            out.append(_synthesized(ctx, m.group(1), m.start(1), False))
            out[-1]['arguments'] = [{'role': 'object', 'text': rest, 'start': ctx.start + m.end(),
                                     'end': ctx.start + m.end() + len(rest)}]
    return out


def _refine_reading(frame: Frame, obj_kind: str, after: str) -> None:
    """Readings that depend on where the verb acts (`obj_kind`: the kind of vessel its object or
    destination is): greasing the oven vessel, moving something elsewhere."""
    base = frame.lemma.split(' ')[0]
    lining = bool(re.search(r'\b(foil|paper|parchment|liners?)\b', after, re.I))
    if base == 'fill' and frame.family == 'scrape' and obj_kind != 'oven_vessel' and frame.dest != 'oven_vessel':
        frame.family, frame.readings = 'human', ('human',)      # "fill the crepes with jam"
        return
    if base == 'cover' and not lining:
        frame.family, frame.readings = 'human', ('human',)      # "Cover the dish and refrigerate."
    elif base in GREASES and ' ' not in frame.lemma and obj_kind == 'oven_vessel' and not NOT_GREASE.search(after):
        frame.family, frame.readings = 'grease', ('grease',)     # "Butter a round cake tin."
    elif frame.family == 'grease' and (NOT_GREASE.search(after) or obj_kind in ('work_vessel', 'elsewhere')):
        frame.family, frame.readings = 'human', ('human',)       # "oil the grill grate", "line with pastry"
    if frame.dest == 'elsewhere' and frame.family in ('place', 'scrape', 'spread'):
        frame.readings = ('human', frame.family)                 # "transfer to plates", "place on the grill"
    elif frame.dest == 'elsewhere' and frame.family == 'pour':
        frame.readings = ('pour', 'human')
    elif frame.family == 'human' and frame.dest == 'oven_vessel':
        frame.readings = ('human', 'scrape')                      # "divide the batter among the cups"
    elif frame.family == 'human' and frame.dest == 'work_vessel' and frame.ingredients:
        frame.readings = ('human', 'pour')                        # "measure the flour into the bowl"


#: A rest whose end is the food being cool ("let stand at room temperature until cold").
UNTIL_COOL = re.compile(r'\b(?:until|till) (?:\w+ ){0,3}(?:cool|cold|cooled)\b|\b(?:to|reaches|reach|comes? to) '
                        r'room temperature\b', re.I)
VAGUE = re.compile(r'\b(several|a few|few|some|many|couple of)\s+(?:more\s+)?(hours?|minutes?|days?|mins?)\b', re.I)


def _value(verb: dict, role: str) -> float | None:
    for arg in verb.get('arguments') or []:
        if role == 'duration' == arg.get('role') and VAGUE.search(str(arg.get('text') or '')):
            return None                            # "for several hours": no duration the text measures
        if arg.get('role') == role and arg.get('value') not in (None, ''):
            try:
                v = float(arg['value'])
            except (TypeError, ValueError):
                continue
            if role == 'duration':
                v = _lower_end(str(arg.get('text') or ''), v)
            return float(round(v)) if role == 'temperature' else v
    return None


def _lower_end(text: str, value: float) -> float:
    """The parser gives a range's middle ("25-30 minutes" -> 1650 s); plans use its lower end."""
    durs = F.durations_s(text)
    return durs[0][0] if durs else value


# --- compiling frames into actions --------------------------------------------------------------------

@dataclass(frozen=True)
class Candidate:
    """One reading of a sentence: its actions and the choices that produced it."""

    actions: tuple[K.Action, ...]
    decisions: tuple[str, ...]
    reason: str = ''                   # why an empty plan is empty
    verbs: tuple[int | None, ...] = ()  # the parser verb index each action realizes


def referred(frame: Frame, state: K.KitchenState) -> list[str]:
    """Unused ingredients the frame names, then those its group references take, in order."""
    out = [x for x in frame.ingredients if x in state.unused]
    for ref in frame.refs:
        if ref == 'all':
            extra = list(state.unused)
        elif ref == 'dry':
            extra = [x for x in state.unused if F.is_dry(x)]
        elif ref == 'wet':
            extra = [x for x in state.unused if not F.is_dry(x)]
        elif ref.startswith('first'):
            extra = [x for x in state.all_ingredients[:int(ref[5:])] if x in state.unused]
        else:
            extra = []
        out += [x for x in extra if x not in out and x not in frame.excluded]
    return out


def compile_frame(frame: Frame, reading: str, state: K.KitchenState, ctx: F.SentenceContext,
                  last_ingredient: str | None) -> list[K.Action]:
    """The actions of one verb under one reading (human steps carry the verb and the reason)."""
    ings = referred(frame, state)
    st = state
    out: list[K.Action] = []

    def emit(action: K.Action) -> bool:
        nonlocal st
        steps = K.with_implied(st, action)
        for a in steps:
            st = K.apply(st, a)
            out.append(a)
        return bool(steps)

    def on_board() -> list[K.Action]:
        for x in ings:
            emit(K.place(x, K.CUTTING_BOARD))
        return out

    def person(reason: str) -> list[K.Action]:
        return [K.human(ctx.text.strip(), frame.lemma, reason)]

    if reading in ('human',):
        why = (f"no robot primitive for '{frame.lemma}'" if frame.family == 'human' or not frame.sense.core
               else f"'{frame.lemma}' ({frame.sense.group or frame.sense.core}) is not something this "
                    'kitchen can do')
        return person(why)
    if reading == 'none':
        return []
    if reading == 'onto':
        # the bowl's contents go over a food the text names that is already laid in the dish (the kitchen
        # keeps it in the bowl until the scrape): nothing new is named, and nothing is baked yet
        if ings or not frame.ingredients or not st.bowl or st.sheet_baked:
            return compile_frame(frame, frame.readings[0], state, ctx, last_ingredient)
        emit(K.scrape())
        return out
    if reading == 'pour' and not (frame.dest == 'work_vessel' and not ings and st.bowl):
        for x in ings:                 # "add the avocado on top of each breast": over the food in the dish
            emit(K.sprinkle(st, x) if frame.over and st.sheet and not frame.dest else K.pour(x))
        # "pour the batter over the pineapple": the bowl's contents can only go over what is in the dish
        onto = frame.dest == 'oven_vessel' or (not frame.dest and frame.over and
                                               (bool(st.sheet) or 'bowl' in frame.refs and not ings))
        if frame.dest == 'mixture' and not ings:
            return out                  # the bowl's own contents: nothing moves
        if onto and st.bowl and (not ings or 'bowl' in frame.refs):
            emit(K.scrape())            # "pour the batter into the pan", "pour it over the apples"
        return out
    if reading == 'mix':
        for x in ings:
            emit(K.pour(x))
        if st.bowl:
            emit(K.mix())
        return out
    if reading == 'scrape':
        if frame.dest == 'work_vessel':
            return person(f"'{frame.lemma}' into another vessel: the robot has one working vessel")
        for x in ings:
            emit(K.pour(x))
        if st.bowl and not ings:
            emit(K.scrape())
        elif not out:
            return person(f"'{frame.lemma}': nothing in the mixing bowl to move")
        return out
    if reading == 'place':
        if frame.dest == 'oven':
            emit(K.bake(st, frame.duration_s, frame.temperature_c))
            return out or person("nothing on the cookie sheet to put in the oven")
        if frame.dest == 'aside':
            if st.bowl:
                emit(K.place(K.MIXING_BOWL, K.TABLE))
            return out
        if ings and frame.dest == 'board':
            return on_board()                  # "Set the strawberries on the cutting board."
        if ings:
            for x in ings:
                emit(K.sprinkle(st, x) if frame.over and st.sheet and not frame.dest else K.pour(x))
            return out
        if frame.dest == 'oven_vessel' and st.bowl and not st.sheet:
            emit(K.scrape())
            return out
        if frame.dest and last_ingredient in st.unused:
            emit(K.pour(last_ingredient))      # "Place in a slow cooker." (what was just named)
            return out
        return person(f"'{frame.lemma}': no robot primitive for placing this")
    if reading == 'spread':
        if st.bowl and not st.sheet_baked and not ings and frame.dest != 'elsewhere':
            emit(K.scrape())
            return out
        return person(f"'{frame.lemma}': spreading on food is done by a person")
    if reading == 'reserve':
        if ings and frame.dest == 'board':
            return on_board()
        if st.bowl:
            emit(K.place(K.MIXING_BOWL, K.TABLE))
        return out
    if reading == 'remove':
        if frame.dest in ('oven', 'fridge'):
            return []                          # 'Remove from the oven': the bake took it out
        if frame.dest not in ('oven_vessel', 'work_vessel', 'elsewhere') and \
                (OVEN.search(ctx.text) and st.sheet_baked or not frame.has_object):
            return []                          # 'Remove and let stand'; not 'Remove the tarts from the molds'
        return person(f"'{frame.lemma}': taking food out of a pan is done by a person")
    if reading == 'sprinkle':
        for x in ings:
            emit(K.sprinkle(st, x))
        if not out and not frame.ingredients and st.bowl and frame.over and st.sheet:
            emit(K.scrape())                   # "Sprinkle (the topping) over the apples."
        if not out and not frame.ingredients:
            return person(f"'{frame.lemma}': nothing to sprinkle")
        return out
    if reading == 'preheat':
        if frame.temperature_c is None:
            return person('preheat: the text gives no temperature')
        emit(K.preheat(frame.temperature_c))
        return out
    if reading == 'bake':
        if ings and not st.sheet and not st.bowl:
            for x in ings:             # "Bake the pie shell 10 minutes": it goes from its own bowl to the dish
                emit(K.pour(x))
        if not emit(K.bake(st, frame.duration_s, frame.temperature_c)):
            if frame.temperature_c is not None and st.oven_temp_c != frame.temperature_c:
                emit(K.preheat(frame.temperature_c))
            return out + person(f"'{frame.lemma}': {K.why_not(st, K.bake(st, frame.duration_s))}")
        return out
    if reading == 'pour' and frame.dest == 'work_vessel' and not ings and st.bowl:
        return person(f"'{frame.lemma}' into another vessel (a glass, a pot): done by a person")
    if reading in ('cool', 'refrigerate'):
        emit(K.cool(st, reading, frame.duration_s))
        return out
    if reading == 'wait':
        if frame.duration_s is None:
            return person(f"'{frame.lemma}' without a duration: a person judges when it is ready")
        emit(K.wait(frame.duration_s))
        return out
    if reading == 'grease':
        if frame.lemma != 'grease' and st.sheet:
            return person(f"'{frame.lemma}': covering the food in the dish is done by a person")
        if st.sheet_greased:
            return out                          # "Grease and line a cake tin": done once
        if not emit(K.grease()):
            return person(f"'{frame.lemma}': {K.why_not(st, K.grease())}")
        return out
    if reading in ('drain', 'peel', 'core') or reading in K.CUT_PRIOR:
        if frame.ingredients and all(st.done(x, reading) for x in frame.ingredients):
            return []                          # "rinse and drain": already drained
        # an op with no object of its own acts on the food just named ("Drain, cool and peel",
        # "Wash celery and cut to bite-size pieces"), while that food is still in its own bowl
        ings = [x for x in ings if not PLAIN_LIQUID.match(x)]
        targets = ings or ([last_ingredient] if last_ingredient in st.unused and not frame.ingredients
                           and not frame.refs and (reading == 'drain' or not _has_role(frame.verb, 'object'))
                           else [])
        if not targets and reading == 'drain' and last_ingredient and st.done(last_ingredient, 'drain'):
            return []
        for x in targets:
            emit(K.ingredient_op(reading, x))
        if not out:
            return person(f"'{frame.lemma}': {'the food is no longer in its own bowl' if not targets else K.why_not(st, K.ingredient_op(reading, targets[0]))}")
        return out
    return person(f"no robot primitive for '{frame.lemma}'")


def compile_sentence(frames: Sequence[Frame], readings: Sequence[str], state: K.KitchenState,
                     ctx: F.SentenceContext, last_ingredient: str | None = None
                     ) -> tuple[tuple[K.Action, ...], tuple[int | None, ...]]:
    """(actions, verb index of each) for one reading per frame; consecutive human steps merge."""
    out: list[K.Action] = []
    verbs: list[int | None] = []
    st = state
    for frame, reading in zip(frames, readings):
        acts = compile_frame(frame, reading, st, ctx, last_ingredient)
        for a in acts:
            if a.primitive == 'human' and out and out[-1].primitive == 'human':
                continue
            st = K.apply(st, a)
            out.append(a)
            verbs.append(frame.index if frame.index is not None and frame.index >= 0 else None)
        if frame.ingredients:
            last_ingredient = frame.ingredients[0]     # the main food of the clause ("cook beef and onion; drain")
        elif acts and acts[-1].primitive in K.INGREDIENT_ONLY:
            last_ingredient = acts[-1].arg['ingredient']   # "Drain, cool slightly, and peel": still the potatoes
    return tuple(out), tuple(verbs)


def candidates(ctx: F.SentenceContext, state: K.KitchenState, frames: Sequence[Frame],
               last_ingredient: str | None = None) -> list[Candidate]:
    """Every reading of the sentence (deduplicated), the default reading first, and the empty plan."""
    out: dict[tuple, Candidate] = {}
    if not frames:
        reason = 'no verb: not an instruction' if ctx.text.strip() else 'empty'
        word = (re.findall(r'[A-Za-z]+', ctx.text) or [''])[0].lower()
        return [Candidate((), ('empty:no_verb',), reason),
                Candidate((K.human(ctx.text.strip(), word, f"no verb the robot knows ('{word}')"),),
                          ('human:no_verb',))]
    options = [f.readings for f in frames]
    for combo in itertools.islice(itertools.product(*options), MAX_CANDIDATES):
        acts, verbs = compile_sentence(frames, combo, state, ctx, last_ingredient)
        decisions = tuple(f'{f.family}>{r}' for f, r in zip(frames, combo) if len(f.readings) > 1)
        if any(d == 'pour>mix' for d in decisions) and not K.run(state, acts).unused:
            decisions += ('mix:all_in',)       # "Add cornflakes last.": the last addition closes the mixing
        if not out:
            decisions += ('default',)
        key = tuple(a.signature() for a in acts)
        if key not in out:
            out[key] = Candidate(acts, decisions, '', verbs)
    if () not in out:
        # what an empty reading would leave undone, for the model to weigh against the text
        dropped = tuple(d for d, hit in (
            ('empty:unused', any(x in state.unused for f in frames for x in f.ingredients)
             or any(f.refs and referred(f, state) for f in frames if f.family not in ('human', 'none'))),
            ('empty:robot', any(f.family in ROBOT_FAMILIES for f in frames))) if hit)
        out[()] = Candidate((), ('empty',) + dropped, 'not an instruction')
    elif not out[()].reason:
        c = out[()]
        out[()] = Candidate((), c.decisions, _empty_reason(ctx, frames))
    return list(out.values())


def _empty_reason(ctx: F.SentenceContext, frames: Sequence[Frame]) -> str:
    if NOT_AN_ACTION.match(ctx.text):
        return 'not an instruction (yield or note)'
    if frames and all(f.family == 'none' for f in frames):
        return 'no action asked'
    return 'nothing left to do: what it names is already done or already in the bowl'


def frame_features(frames: Sequence[Frame], with_akg: bool, ctx: F.SentenceContext | None = None
                   ) -> list[str]:
    """General context features C(d) of a sentence: verbs, families, AKG sense, references."""
    feats = {'bias'}
    if ctx is not None:
        if ctx.mentions:
            feats.add('mentions')
        if NOT_AN_ACTION.match(ctx.text):
            feats.add('yield_or_note')
        if DESCRIPTIVE.search(ctx.text):
            feats.add('descriptive')
        if re.search(r'\b(last|lastly|finally)\b', ctx.text, re.I):
            feats.add('last_step_word')
        feats.add('w0=' + (re.findall(r'[A-Za-z]+', ctx.text) or [''])[0].lower())
    for k, f in enumerate(frames):
        feats.add('v=' + f.lemma)
        feats.add('fam=' + f.family)
        if k == 0:
            feats.add('fam0=' + f.family)
        if f.dest:
            feats.add(f'dest={f.family}:{f.dest}')
        for r in f.refs:
            feats.add(f"ref={f.family}:{'first' if r.startswith('first') else r}")
        if not f.ingredients and not f.refs:
            feats.add(f'noobj={f.family}')
        if with_akg:
            feats.add(f'match={f.sense.match}')
            feats.add(f'match={f.family}:{f.sense.match}')
            if f.sense.group:
                feats.add('group=' + f.sense.group)
            if f.sense.core:
                feats.add('core=' + F.normalize_core(f.sense.core))
    if not frames:
        feats.add('no_verb')
    if any(f.ingredients for f in frames):
        feats.add('names_ingredients')
    if len(frames) > 1:
        feats.add('multi_verb')
    return sorted(feats)
