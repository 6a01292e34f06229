"""Plan inference facade: a parsed recipe in, a per-sentence plan of robot primitives out.

    from bakebot_executive.inference import PlanInferencer
    plan = PlanInferencer.load_default().infer(parsed, core_of=None, ingredients=None)
    plan.to_dict()   # the `bakebot-plan --json` contract

`parsed` follows the parser's contract (`recipe-parse --json` / RecipeParser().parse(...).to_dict()):
{text, ingredients, sentences: [{index, text, start, end}], verbs: [{sentence_index, surface, lemma,
particle, start, end, arguments: [{role, text, value, unit, resolved}]}]}.
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

from . import features as F
from . import grounding as G
from . import kitchen as K
from . import model as M

#: How a caller says what the AKG makes of each verb: a callable verb dict -> Sense-like (a
#: reasoner Resolution, a dict with action_core/action_group/match_kind, a core string or None).
SenseOf = Callable[[dict], Any]

WEIGHTS_FILE = Path(__file__).resolve().parent / 'data' / 'plan_weights.json'

#: Common baking ingredients, used to find world names in the text when no list is given.
BASIC_INGREDIENTS = '''butter margarine shortening oil vegetable_oil olive_oil sugar brown_sugar
powdered_sugar icing_sugar honey maple_syrup golden_syrup molasses flour self_raising_flour
whole_wheat_flour bread_flour cake_flour cocoa baking_soda baking_powder salt yeast eggs egg_yolks
egg_whites milk buttermilk cream heavy_cream sour_cream cream_cheese yogurt water vanilla_extract
almond_extract cinnamon nutmeg ginger cloves allspice oats rolled_oats cornflakes coconut
chocolate_chips chocolate walnuts pecans almonds hazelnuts peanut_butter raisins dried_cranberries
dates bananas apples apple pears lemon lemon_juice lemon_zest orange_juice orange_zest blueberries
strawberries raspberries cherries peaches carrots zucchini pumpkin_puree pineapple applesauce
cornstarch cornmeal sprinkles jam marshmallows nuts'''.split()


@dataclass
class PlannedAction:
    """One robot action of the plan (contract: primitive, args, verb_index, akg_core)."""

    primitive: str
    args: dict
    verb_index: int | None = None
    akg_core: str | None = None

    @property
    def action(self) -> K.Action:
        return K.Action.make(self.primitive, **self.args)

    def to_dict(self) -> dict:
        return {'primitive': self.primitive, 'args': dict(self.args), 'verb_index': self.verb_index,
                'akg_core': self.akg_core}


@dataclass
class SentencePlan:
    index: int
    text: str
    start: int
    end: int
    actions: list[PlannedAction] = field(default_factory=list)
    parser_sentence_index: int | None = None   # the parser's sentence this one comes from
    no_action_reason: str = ''                  # why a sentence yields no action ("yield", ...)
    ingredients: list[str] = field(default_factory=list)   # ingredients the sentence names
    families: list[str] = field(default_factory=list)      # what its verbs ask (grounding families)

    @property
    def needs_human(self) -> bool:
        return any(a.primitive == 'human' for a in self.actions)

    def to_dict(self) -> dict:
        return {'index': self.index, 'text': self.text, 'start': self.start, 'end': self.end,
                'parser_sentence_index': self.parser_sentence_index,
                'actions': [a.to_dict() for a in self.actions],
                'no_action_reason': self.no_action_reason, 'ingredients': list(self.ingredients)}


@dataclass
class RecipePlan:
    """The inferred plan: one SentencePlan per instruction sentence, plus the kitchen states."""

    sentences: list[SentencePlan]
    ingredients: list[str]
    score: float = 0.0
    model: str = ''
    states: list[K.KitchenState] = field(default_factory=list)  # state after each sentence

    @property
    def initial_state(self) -> K.KitchenState:
        return K.KitchenState.initial(self.ingredients)

    def steps(self) -> Iterator[tuple[SentencePlan, PlannedAction]]:
        """(sentence, action) in execution order."""
        for s in self.sentences:
            for a in s.actions:
                yield s, a

    def to_dict(self) -> dict:
        return {'sentences': [s.to_dict() for s in self.sentences], 'ingredients': list(self.ingredients),
                'score': round(self.score, 4), 'model': self.model}


class PlanInferencer:
    """Grounded candidate plans per sentence, scored by the log-linear model, beam over the recipe."""

    def __init__(self, models: dict[str, M.LogLinearModel], meta: dict | None = None,
                 beam_width: int = 8, per_sentence: int = 6):
        if 'without_akg' not in models:
            raise ValueError("weights need at least a 'without_akg' model")
        self.models = models
        self.meta = meta or {}
        self.beam_width = beam_width
        self.per_sentence = per_sentence

    @staticmethod
    def load_default(path: str | os.PathLike | None = None) -> 'PlanInferencer':
        """Load the committed weights (data/plan_weights.json) or `path`."""
        p = Path(path) if path else WEIGHTS_FILE
        if not p.is_file():
            raise FileNotFoundError(f'no plan weights at {p}; run bakebot-plan-train')
        models, meta = M.load(p)
        return PlanInferencer(models, meta)

    def model_for(self, with_akg: bool) -> tuple[str, M.LogLinearModel]:
        if with_akg and 'with_akg' in self.models:
            return 'with_akg', self.models['with_akg']
        return 'without_akg', self.models['without_akg']

    def infer(self, parsed: dict, core_of: SenseOf | None = None,
              ingredients: Sequence[str] | None = None, senses: SenseOf | None = None) -> RecipePlan:
        """Best plan for `parsed`; ingredient world names from `ingredients`, else from the text.

        `senses` (or the older `core_of`) tells what the AKG makes of each verb; it is called with
        the parser's verb dicts and must not block (resolve before inference starts).  Without it
        the verbs are read through the lemma table only, and the model without AKG features scores.
        """
        if not isinstance(parsed, dict) or not isinstance(parsed.get('sentences'), list):
            raise ValueError("parsed recipe must be a dict with a 'sentences' list")
        if not all(isinstance(s, dict) and isinstance(s.get('text', ''), str) for s in parsed['sentences']):
            raise ValueError("every parsed sentence must be a dict with a 'text' string")
        if not isinstance(parsed.get('verbs') or [], list):
            raise ValueError("parsed 'verbs' must be a list")
        names = resolve_ingredients(parsed, ingredients)
        sense_fn = senses or core_of
        name, _ = self.model_for(sense_fn is not None)
        ctxs = contexts(parsed, names, sense_fn, with_akg=name == 'with_akg')
        return self.decode(ctxs, names, name)

    def decode(self, ctxs: Sequence[F.SentenceContext], names: Sequence[str],
               model_name: str = 'without_akg') -> RecipePlan:
        """Beam over the recipe: each hypothesis extends by the best grounded readings of a sentence."""
        model = self.models[model_name]
        model.clear_cache()
        state0 = K.KitchenState.initial(names)
        beam: list[tuple[float, tuple[G.Candidate, ...], K.KitchenState]] = [(0.0, (), state0)]
        for i, ctx in enumerate(ctxs):
            last = previous_food(ctxs, i)
            nxt = []
            for score, plans, st in beam:
                scored = []
                for c in G.candidates(ctx, st, ctx.frames, last):
                    scored.append((model.score_sequence(ctx, st, c.actions, c.decisions), c))
                scored.sort(key=lambda x: -x[0])
                for sc, c in scored[:self.per_sentence]:
                    nxt.append((score + sc, plans + (c,), K.run(st, c.actions)))
            nxt.sort(key=lambda h: -h[0])
            seen, beam = set(), []
            for h in nxt:
                key = tuple(tuple(a.signature() for a in c.actions) for c in h[1])
                if key not in seen:
                    seen.add(key)
                    beam.append(h)
                if len(beam) == self.beam_width:
                    break
        best_score, best_plans, _ = beam[0] if beam else (0.0, (), state0)
        sentences, states, st = [], [], state0
        for ctx, cand in zip(ctxs, best_plans):
            planned = [attribute(ctx, a, v) for a, v in
                       zip(cand.actions, cand.verbs or (None,) * len(cand.actions))]
            sentences.append(SentencePlan(ctx.index, ctx.text, ctx.start, ctx.end, planned,
                                          getattr(ctx, 'source_index', ctx.index),
                                          '' if cand.actions else (cand.reason or 'no action'),
                                          [m.ingredient for m in ctx.mentions],
                                          [f.family for f in ctx.frames]))
            st = K.run(st, cand.actions)
            states.append(st)
        model.clear_cache()
        return RecipePlan(sentences, list(names), best_score, model_name, states)


def previous_food(ctxs: Sequence[F.SentenceContext], i: int) -> str | None:
    """The main food of the previous sentence: the first ingredient it named ("Brown the beef and onion. Drain.").

    A sentence that names no food passes on the one before it ("Drop in the potatoes ... Drain, cool
    slightly, and peel. Place in a large bowl."), two sentences back at most.
    """
    for j in range(i - 1, max(i - 3, -1), -1):
        if ctxs[j].mentions:
            return ctxs[j].mentions[0].ingredient
    return None


def sense_lookup(sense_fn: SenseOf | None) -> Callable[[dict], G.Sense] | None:
    """Wrap a caller's verb -> resolution callable into verb -> Sense (failures are 'none')."""
    if sense_fn is None:
        return None

    def sense_of(verb: dict) -> G.Sense:
        """Called with the verb dict; a lookup keyed by lemma (a dict's .get) is asked the lemma."""
        try:
            try:
                value = sense_fn(verb)
            except TypeError:
                value = None
            if value is None:
                value = sense_fn(str(verb.get('lemma') or ''))
            return G.Sense.of(value)
        except Exception:  # noqa: BLE001 - a failing lookup must not break inference
            return G.Sense()
    return sense_of


def prepare(ctx: F.SentenceContext, sense_fn: SenseOf | None, with_akg: bool) -> F.SentenceContext:
    """Ground a sentence context: its frames, its cores and its context features (in place)."""
    sense_of = sense_lookup(sense_fn)
    ctx.frames = G.build_frames(ctx, sense_of)
    for f in ctx.frames:
        if f.sense.core and f.index is not None:
            ctx.cores.append((f.index, F.normalize_core(f.sense.core)))
            ctx.raw_cores[f.index] = f.sense.core
    ctx.context = G.frame_features(ctx.frames, with_akg, ctx)
    return ctx


def contexts(parsed: dict, names: Sequence[str], sense_fn: SenseOf | None = None,
             with_akg: bool = True) -> list[F.SentenceContext]:
    """Grounded sentence contexts of the instruction sentences of `parsed`."""
    verbs = [dict(v, index=v.get('index', i)) for i, v in enumerate(parsed.get('verbs') or [])
             if isinstance(v, dict)]
    out = []
    for k, s in enumerate(parsed.get('sentences') or []):
        text = str(s.get('text', ''))
        idx = int(s.get('index', k))
        if not text.strip() or is_ingredient_line_block(text):
            continue
        start = int(s.get('start', 0))
        sv = [v for v in verbs if int(v.get('sentence_index', -1)) == idx]
        pieces = split_sentences(text)
        for a, b in pieces:
            # verbs by offset when the parser's sentence holds several of ours
            pv = sv if len(pieces) == 1 else \
                [v for v in sv if a <= int(v.get('start', -1)) - start < b]
            ctx = F.build_context(len(out), text[a:b], start + a, start + b, pv, names, None)
            ctx.source_index = idx
            out.append(prepare(ctx, sense_fn, with_akg))
    add_neighbour_features(out)
    return out


def add_neighbour_features(ctxs: Sequence[F.SentenceContext]) -> None:
    """What the next sentence does first (BakeBot's features look across sentence boundaries)."""
    for i, ctx in enumerate(ctxs):
        nxt = ctxs[i + 1] if i + 1 < len(ctxs) else None
        fam = nxt.frames[0].family if nxt is not None and nxt.frames else 'end'
        ctx.context = sorted(set(ctx.context) | {'nextfam=' + fam})
        if re.search(r'\b(last|finally|lastly)\b', ctx.text, re.I):
            ctx.context = sorted(set(ctx.context) | {'says_last'})


def attribute(ctx: F.SentenceContext, action: K.Action, verb_index: int | None = None) -> PlannedAction:
    """Attach the verb (global index) that the action realizes and that verb's AKG core.

    The grounding knows which verb produced an action; implied steps (a scrape before a bake)
    and sentences without parser verbs fall back to the closest verb."""
    if verb_index is not None and action.primitive not in ('scrape', 'preheat') or \
            verb_index is not None and any(int(v.get('index', -1)) == verb_index and
                                           F.stem(v.get('lemma_untrimmed') or v.get('lemma') or '') ==
                                           F.stem(action.primitive) for v in ctx.verbs):
        return PlannedAction(action.primitive, action.arg, verb_index, ctx.raw_cores.get(verb_index))
    verb = None
    ing = action.arg.get('ingredient') or action.arg.get('object')
    m = ctx.mention(ing) if isinstance(ing, str) else None
    if m is not None and ctx.verbs:
        verb = F._governing_verb(ctx, m.start)
    if verb is None and ctx.verbs:
        want = K.PRIMITIVE_CORE.get(action.primitive)
        cores = dict(ctx.cores)
        cands = [v for v in ctx.verbs if want and cores.get(int(v.get('index', -1))) == want]
        # prefer the verb that governs no ingredient ("beat" rather than "add" in "Add x and beat")
        free = [v for v in cands if not _governs_mention(ctx, v)]
        if free or cands:
            verb = (free or cands)[-1 if not free else 0]
        if verb is None:
            for v in ctx.verbs:
                lemma = (v.get('lemma_untrimmed') or v.get('lemma') or '').lower()
                if F.stem(lemma) == F.stem(action.primitive):
                    verb = v
                    break
        if verb is None:
            verb = ctx.verbs[0]
    vi = int(verb['index']) if verb is not None and 'index' in verb else None
    core = ctx.raw_cores.get(vi) if vi is not None else None
    return PlannedAction(action.primitive, action.arg, vi, core)


def _governs_mention(ctx: F.SentenceContext, verb: dict) -> bool:
    """True when one of the verb's arguments holds an ingredient mention."""
    for arg in verb.get('arguments') or []:
        a, b = int(arg.get('start', -1)) - ctx.start, int(arg.get('end', -1)) - ctx.start
        if any(a <= m.start < b for m in ctx.mentions):
            return True
    return False


_BOUNDARY = re.compile(r'(?<=[A-Za-z0-9°)][.!?])\s+(?=[A-Z])')


def split_sentences(text: str) -> list[tuple[int, int]]:
    """(start, end) of the sentences in `text`: a parser sentence that still holds '. X' is cut."""
    spans, pos = [], 0
    for m in _BOUNDARY.finditer(text):
        spans.append((pos, m.start()))
        pos = m.end()
    spans.append((pos, len(text.rstrip())))
    return [(a, b) for a, b in spans if text[a:b].strip()]


_QTY = re.compile(r'^\s*(?:\d|½|¼|¾|⅓|⅔|a pinch|a dash|pinch|one |two |three |half )', re.I)


def is_ingredient_line_block(text: str) -> bool:
    """True when every line of `text` looks like an ingredient line ("200g (7 oz) butter")."""
    lines = [ln for ln in text.splitlines() if ln.strip()]
    return bool(lines) and all(_QTY.match(ln) and len(ln.split()) <= 10 and
                               not re.search(r'\b(minutes?|hours?|°|degrees)\b', ln, re.I)
                               for ln in lines)


def split_recipe_text(text: str) -> tuple[str, list[str], str]:
    """(title, ingredient lines, instructions) of a plain recipe text with an ingredient section.

    Lines that start with a quantity are ingredient lines; a short first line without a full stop
    is the title; everything else is the instructions.  A text without such lines is returned as
    the instructions unchanged.
    """
    lines = text.splitlines()
    ingredients = [ln.strip() for ln in lines if ln.strip() and is_ingredient_line_block(ln)]
    if not ingredients:
        return '', [], text
    rest = [ln for ln in lines if ln.strip() and not is_ingredient_line_block(ln)]
    title = ''
    if rest and not re.search(r'[.!?]\s*$', rest[0]) and len(rest[0].split()) <= 6 and \
            lines.index(rest[0]) < lines.index(next(ln for ln in lines if ln.strip() in ingredients)):
        title = rest.pop(0).strip()
    rest = [ln for ln in rest if not re.fullmatch(r'\s*(ingredients|method|directions|instructions)'
                                                  r'\s*:?\s*', ln, re.I)]
    return title, ingredients, '\n'.join(ln.strip() for ln in rest)


def resolve_ingredients(parsed: dict, ingredients: Sequence[str] | None) -> list[str]:
    """World names: from `ingredients`, else parsed['ingredients'], else found in the text."""
    if ingredients:
        names = F.ingredient_names(ingredients)
        if names:
            return names
    lines = parsed.get('ingredients') or []
    if lines:
        names = F.ingredient_names(lines)
        if names:
            return names
    # no list: known ingredient names written out in full in the instructions, skipping the
    # imperative verb position ("Cream the butter", "Butter a pan") and the parser's verb spans
    names: list[str] = []
    verbs = parsed.get('verbs') or []
    for s in parsed.get('sentences') or []:
        text, start = str(s.get('text', '')), int(s.get('start', 0))
        spans = [(int(v.get('start', -1)) - start, int(v.get('end', -1)) - start) for v in verbs]
        # "beat to a cream", "until smooth": a condition or manner names no ingredient
        spans += [(int(g.get('start', -1)) - start, int(g.get('end', -1)) - start) for v in verbs
                  for g in v.get('arguments') or [] if g.get('role') in ('condition', 'manner', 'purpose')]
        for m in F.find_mentions(text, BASIC_INGREDIENTS):
            if m.kind != 'full' or m.start == 0 or any(a <= m.start < b for a, b in spans):
                continue
            if m.ingredient not in names:
                names.append(m.ingredient)
    return names


def simple_parse(text: str) -> dict:
    """Minimal stand-in for recipe_parser (sentence split only, no verbs) when it is unavailable."""
    sentences = []
    for m in re.finditer(r'[^.!?\n]+(?:[.!?]+|$)', text):
        seg = m.group()
        if not seg.strip():
            continue
        lead = len(seg) - len(seg.lstrip())
        start = m.start() + lead
        sentences.append({'index': len(sentences), 'text': seg.strip(), 'start': start,
                          'end': start + len(seg.strip())})
    return {'text': text, 'ingredients': [], 'sentences': sentences, 'verbs': []}


def parser_available() -> bool:
    try:
        from recipe_parser import RecipeParser  # noqa: F401
    except Exception:
        return False
    return True


_PARSER: Any = None


def parse(text: str, ingredients: Sequence[str] | None = None) -> tuple[dict, str]:
    """Parse with recipe_parser.RecipeParser when importable, else `simple_parse`; (dict, which)."""
    global _PARSER
    try:
        from recipe_parser import RecipeParser
    except Exception:
        return simple_parse(text), 'simple'
    if _PARSER is None:
        _PARSER = RecipeParser()
    result = _PARSER.parse(text, ingredients=list(ingredients) if ingredients else None)
    data = result.to_dict() if hasattr(result, 'to_dict') else dict(result)
    return data, 'recipe_parser'


def default_core_of() -> tuple[Callable[[str], str | None] | None, str]:
    """A core lookup backed by akg_reasoner.Reasoner when importable; (callable or None, which)."""
    try:
        from akg_reasoner import Reasoner
        reasoner = Reasoner.from_default_graph()
    except Exception:
        return None, 'none'
    cache: dict[str, G.Sense] = {}

    def core_of(verb: Any) -> G.Sense:
        """The in-process reasoner's reading of a verb (dict or lemma), cached per lemma."""
        lemma = str(verb.get('lemma') or '') if isinstance(verb, dict) else str(verb)
        if lemma not in cache:
            try:
                cache[lemma] = G.Sense.of(reasoner.resolve(lemma))
            except Exception:  # noqa: BLE001
                cache[lemma] = G.Sense()
        return cache[lemma]
    return core_of, 'akg_reasoner'
