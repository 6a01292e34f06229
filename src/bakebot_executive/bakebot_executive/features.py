"""Text side of plan inference: ingredient names, mentions, numbers, and the feature functions.

A sentence becomes a `SentenceContext` (words, verbs with their AKG cores, mentioned ingredients,
temperature and duration).  The log-linear model's features are conjunctions of a *context*
feature (a word, a verb lemma, an AKG core, "has a temperature", ...) with an *action descriptor*
(the action type, whether its ingredient is mentioned, its order, the state it acts in, ...), so
`phi(d_j, S_m..S_n)` = C(d_j) x D(actions).  BakeBot's example feature "'Mix' in d_j and pour in
S_1..S_k" is the pair ('w=mix', 'has:pour').
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Callable, Iterable, Sequence

from nltk.stem import PorterStemmer

from . import kitchen as K

CoreOf = Callable[[str], 'str | None']

_STEM = PorterStemmer()
_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?|\d+(?:[.,/]\d+)?")
STOP = frozenset('a an the of to and or in into on onto with for at by from until till about it its '
                 'them they this that these those your you be is are will then well'.split())

# --- ingredient names -----------------------------------------------------------------------------

_UNITS = set('''cup cups c tbsp tbs tbl tablespoon tablespoons tsp teaspoon teaspoons t g gram grams
kg kilogram kilograms oz ounce ounces lb lbs pound pounds ml milliliter milliliters millilitre millilitres
l liter liters litre litres pinch pinches dash dashes stick sticks can cans package packages pkg pkgs
packet packets jar jars bag bags box boxes envelope envelopes clove cloves slice slices piece pieces
handful handfuls drop drops quart quarts pint pints qt pt dl bar bars scoop scoops sprig sprigs
large medium small extra heaping heaped level generous scant whole x'''.split())
_DESCRIPTORS = set('''unsalted salted softened soft melted room temperature chopped finely coarsely roughly
sifted packed lightly firmly granulated all purpose all-purpose plain fresh freshly ripe cold chilled
warm hot lukewarm boiling mashed grated toasted crushed dry active instant pure good quality
beaten lightly whipped divided optional about approx approximately cubed diced sliced peeled cored
halved quartered minced shredded thinly thick thickly pitted seeded rinsed drained organic
superfine caster castor additional more extra-large shelled raw natural store-bought homemade
semi semisweet bittersweet unsweetened ground'''.split())
#: Culinary synonyms collapsed to one world name (a small lexicon, not a recipe-specific answer).
_ALIASES = {
    'cocoa powder': 'cocoa', 'unsweetened cocoa': 'cocoa', 'unsweetened cocoa powder': 'cocoa',
    'cocoa': 'cocoa', 'white sugar': 'sugar', 'caster sugar': 'sugar', 'egg': 'eggs',
    'confectioners sugar': 'powdered_sugar', "confectioners' sugar": 'powdered_sugar',
    'icing sugar': 'powdered_sugar', 'bicarbonate of soda': 'baking_soda', 'bicarb soda': 'baking_soda',
    'bicarbonate soda': 'baking_soda',
    'vanilla': 'vanilla_extract', 'vanilla essence': 'vanilla_extract',
}
_DRY_HEADS = set('''flour sugar soda powder salt cocoa oats oat cinnamon nutmeg ginger spice cornflakes
cornstarch cornmeal yeast chips nuts walnuts pecans almonds raisins coconut sprinkles cloves allspice
bran semolina meal crumbs zest'''.split())


def world_name(ingredient_line: str) -> str | None:
    """Map an ingredient line ("200g (7 oz) butter, softened") to its world name ("butter")."""
    text = ingredient_line.lower().strip()
    text = re.sub(r'\([^)]*\)', ' ', text)           # parentheticals: "(7 oz)", "(or crushed weetbix)"
    text = re.split(r',|;| or | for | - | – ', text)[0]
    text = re.sub(r'(\d)([a-z])', r'\1 \2', text)     # "200g" -> "200 g"
    text = text.replace('-', ' ').replace('’', "'")
    words = [w for w in re.findall(r"[a-z][a-z']*", text)]
    words = [w for w in words if w not in _UNITS and w not in ('of',)]
    kept = [w for w in words if w not in _DESCRIPTORS]
    if not kept:
        kept = words
    if not kept:
        return None
    phrase = ' '.join(kept).strip("'")
    if phrase in _ALIASES:
        return _ALIASES[phrase]
    phrase = phrase.replace("'", '')
    if phrase in _ALIASES:
        return _ALIASES[phrase]
    return phrase.replace(' ', '_')


def ingredient_names(lines: Iterable[str]) -> list[str]:
    """World names of an ingredient list, unique, in list order (unparseable lines dropped)."""
    names: list[str] = []
    for line in lines:
        if isinstance(line, dict):
            line = line.get('name') or line.get('text') or ''
        name = world_name(str(line))
        if name and name not in names:
            names.append(name)
    return names


def is_dry(name: str) -> bool:
    """Rough consistency class from the name's head noun (flour, sugar, ... are dry)."""
    return name.split('_')[-1] in _DRY_HEADS or name.split('_')[0] in _DRY_HEADS


# --- tokens, mentions, numbers --------------------------------------------------------------------

def stem(word: str) -> str:
    """Normalized word form used for matching and features."""
    word = word.lower().strip("'")
    if word.endswith("'s"):
        word = word[:-2]
    return _STEM.stem(word)


def singular(word: str) -> str:
    """Plural-only normalization used to match ingredient names ("floured" stays "floured")."""
    w = word.lower().strip("'")
    if w.endswith("'s"):
        w = w[:-2]
    if len(w) > 4 and w.endswith('ies'):
        return w[:-3] + 'y'
    if len(w) > 4 and (w.endswith('oes') or w.endswith(('ches', 'shes', 'sses', 'xes'))):
        return w[:-2]
    if len(w) > 3 and w.endswith('s') and not w.endswith(('ss', 'us', 'is')):
        return w[:-1]
    return w


def name_tokens(text: str) -> list[tuple[str, int, int]]:
    """(singular form, start, end) of each word, for ingredient matching."""
    return [(singular(m.group()), m.start(), m.end()) for m in _WORD.finditer(text.lower())]


def tokenize(text: str) -> list[tuple[str, int, int]]:
    """(stem, start, end) for each word or number of `text` (offsets relative to `text`)."""
    return [(stem(m.group()), m.start(), m.end()) for m in _WORD.finditer(text.lower())]


@dataclass(frozen=True)
class Mention:
    """An ingredient referred to by a sentence: how strongly and where."""

    ingredient: str
    kind: str      # 'full' (all name words) or 'head' (the head noun only)
    start: int     # offset in the sentence
    end: int


def find_mentions(text: str, ingredients: Sequence[str]) -> list[Mention]:
    """Ingredients named in `text`: longest full-name matches first, then head-noun matches."""
    toks = name_tokens(text)
    stems = [t[0] for t in toks]
    claimed = [False] * len(toks)
    found: dict[str, Mention] = {}
    phrases = []
    for ing in ingredients:
        parts = [singular(p) for p in _WORD.findall(ing.replace('_', ' ').lower())]   # "half-and-half" too
        alias_parts = [[singular(w) for w in k.split()] for k, v in _ALIASES.items() if v == ing]
        for p in [parts] + alias_parts:
            phrases.append((len(p), ing, p))
    phrases.sort(key=lambda x: -x[0])
    for n, ing, parts in phrases:
        if ing in found or n == 0:
            continue
        for i in range(len(stems) - n + 1):
            if stems[i:i + n] == parts and not any(claimed[i:i + n]):
                for j in range(i, i + n):
                    claimed[j] = n      # how long the name that claimed the word is
                found[ing] = Mention(ing, 'full', toks[i][1], toks[i + n - 1][2])
                break
    # a shared head: "orange and lemon juice" names orange juice too
    for n, ing, parts in phrases:
        if ing in found or n != 2:
            continue
        for i in range(len(stems) - 3):
            if stems[i] == parts[0] and stems[i + 1] in ('and', 'or') and stems[i + 3] == parts[1] \
                    and not claimed[i]:
                claimed[i] = 2
                found[ing] = Mention(ing, 'full', toks[i][1], toks[i + 3][2])
                break
    # a plural head ("both sugars") refers to every ingredient with that head
    surface = [m.group() for m in _WORD.finditer(text.lower())]
    for i, s in enumerate(stems):
        if surface[i] != s and surface[i].endswith('s') and not (claimed[i] or 0) > 1 and \
                surface[i] not in ingredients:     # "peppers" listed as such names only itself
            sharing = [g for g in ingredients if singular(g.split('_')[-1]) == s]
            if len(sharing) > 1:
                for g in sharing:
                    if g not in found:
                        found[g] = Mention(g, 'head', toks[i][1], toks[i][2])
                claimed[i] = True
    for ing in ingredients:
        if ing in found:
            continue
        head = singular(ing.split('_')[-1])
        for i, s in enumerate(stems):
            if s == head and not claimed[i]:
                found[ing] = Mention(ing, 'head', toks[i][1], toks[i][2])
                claimed[i] = True
                break
    return sorted(found.values(), key=lambda m: m.start)


_TEMP = re.compile(r'(\d{2,3})\s*(?:°|º|degrees?|deg\.?)?\s*(c|f|celsius|fahrenheit)?\b(?![a-z])',
                   re.I)
_DUR = re.compile(r'(\d+(?:[.,]\d+)?)(?:\s*(?:-|–|to|or)\s*\d+(?:[.,]\d+)?)?\s*'
                  r'(seconds?|secs?|minutes?|mins?|hours?|hrs?|h)\b', re.I)


def temperatures_c(text: str) -> list[tuple[float, int]]:
    """Oven temperatures named in `text` as (degC, offset); 'C' values come first when both given."""
    found = []
    for m in _TEMP.finditer(text):
        value = float(m.group(1))
        unit = (m.group(2) or '').lower()
        has_marker = bool(re.search(r'°|º|deg', m.group(0), re.I)) or bool(unit)
        if not has_marker:
            # a bare oven number ("preheat to 350", "bake at 375"): Fahrenheit range, no unit after
            after = text[m.end():m.end() + 12].lower()
            before = text[max(0, m.start() - 4):m.start()].lower()
            if not (300 <= value <= 500 and re.search(r'\b(to|at)\s*$', before)
                    and not re.match(r'\s*(g|gr|grams?|ml|ms?|x|cm|mm|-|/)\b', after)):
                continue
        if unit.startswith('c'):
            found.append((0, value, m.start()))
        elif unit.startswith('f') or value >= 250:
            found.append((1, (value - 32.0) * 5.0 / 9.0, m.start()))
        else:
            found.append((0, value, m.start()))
    found.sort(key=lambda x: (x[0], x[2]))
    return [(round(v), pos) for _, v, pos in found]


def durations_s(text: str) -> list[tuple[float, int]]:
    """Durations named in `text` as (seconds, offset); a range "10-12 minutes" gives its lower end."""
    out = []
    text = re.sub(r'(\d+)\s+1/2\b', lambda m: f'{m.group(1)}.5', text)
    text = re.sub(r'\b1/2\b', '0.5', text)
    for m in _DUR.finditer(text):
        value = float(m.group(1).replace(',', '.'))
        unit = m.group(2).lower()
        scale = 1.0 if unit.startswith('s') else 3600.0 if unit.startswith('h') else 60.0
        out.append((value * scale, m.start()))
    if re.search(r'\b(an|one) hour\b', text, re.I):
        out.append((3600.0, re.search(r'\b(an|one) hour\b', text, re.I).start()))
    if re.search(r'\bover ?night\b', text, re.I):
        out.append((28800.0, re.search(r'\bover ?night\b', text, re.I).start()))
    if re.search(r'\bhalf an hour\b', text, re.I):
        out.append((1800.0, re.search(r'\bhalf an hour\b', text, re.I).start()))
    out.sort(key=lambda x: x[1])
    return out


def option_from_arguments(verbs: Sequence[dict], role: str) -> float | None:
    """First normalized value of the parser's arguments with `role` (temperature/duration)."""
    for verb in verbs:
        for arg in verb.get('arguments', []) or []:
            if arg.get('role') == role and arg.get('value') not in (None, '') and \
                    arg.get('has_value', True):
                try:
                    return float(arg['value'])
                except (TypeError, ValueError):
                    continue
    return None


# --- sentence context -----------------------------------------------------------------------------

@dataclass
class SentenceContext:
    """Everything the model knows about one sentence (independent of the kitchen state)."""

    index: int
    text: str
    start: int
    end: int
    verbs: list[dict]                       # parser verbs of this sentence (with global 'index')
    mentions: list[Mention]
    temperature_c: float | None
    duration_s: float | None
    context: list[str] = field(default_factory=list)     # context features C(d_j)
    cores: list[tuple[int, str]] = field(default_factory=list)  # (verb index, core) pairs
    source_index: int | None = None         # the parser's sentence index it came from
    roles: dict[str, str] = field(default_factory=dict)  # ingredient -> parser argument role
    raw_cores: dict[int, str] = field(default_factory=dict)  # verb index -> core as the AKG names it
    frames: list = field(default_factory=list)               # grounding.Frame per verb

    @property
    def mentioned(self) -> tuple[str, ...]:
        return tuple(m.ingredient for m in self.mentions)

    def mention(self, ingredient: str) -> Mention | None:
        for m in self.mentions:
            if m.ingredient == ingredient:
                return m
        return None

    def options(self) -> K.ActionOptions:
        verb = self.verbs[0].get('lemma_untrimmed') or self.verbs[0].get('lemma', '') if self.verbs \
            else (tokenize(self.text)[0][0] if tokenize(self.text) else '')
        return K.ActionOptions(
            mentioned=self.mentioned, temperature_c=self.temperature_c, duration_s=self.duration_s,
            human={'instruction': self.text.strip(), 'verb': verb,
                   'reason': f"no robot primitive for '{verb}'" if verb else 'no robot primitive'})


def normalize_core(core: str | None) -> str | None:
    """'Pick and Place' / 'pick_and_place' / 'PickAndPlace' -> 'pickandplace'."""
    if not core:
        return None
    core = re.sub(r'[^a-z]', '', core.lower())
    return {'cut': 'cutting', 'pour': 'pouring', 'mix': 'mixing', 'prepare': 'preparing',
            'cook': 'cookandcool', 'cool': 'cookandcool', 'cookcool': 'cookandcool',
            'coolandcook': 'cookandcool', 'pickplace': 'pickandplace'}.get(core, core) or None


def build_context(index: int, text: str, start: int, end: int, verbs: list[dict],
                  ingredients: Sequence[str], core_of: CoreOf | None,
                  known_verbs: frozenset | None = None) -> SentenceContext:
    """Compute mentions, numbers and the context features of one sentence."""
    mentions = find_mentions(text, ingredients)
    # a word the parser reads as the verb ("butter a loaf pan", "flour the tin") is no mention
    vspans = [(int(v.get('start', -1)) - start, int(v.get('end', -1)) - start) for v in verbs]
    # ... unless the name runs on past it inside the sentence ("then sour cream", "ground black pepper")
    mentions = [m for m in mentions if not any(a <= m.start < b and (m.end <= b or a == 0) for a, b in vspans)]
    roles: dict[str, str] = {}
    for m in mentions:
        for v in verbs:
            for arg in v.get('arguments') or []:
                a, b = int(arg.get('start', -1)) - start, int(arg.get('end', -1)) - start
                if a <= m.start < b and m.ingredient not in roles:
                    roles[m.ingredient] = str(arg.get('role') or 'other')
    temp = option_from_arguments(verbs, 'temperature')
    temps = temperatures_c(text)
    if temps:
        temp = temps[0][0]
    dur = option_from_arguments(verbs, 'duration')
    durs = durations_s(text)
    if durs:
        dur = durs[0][0]
    ctx = SentenceContext(index, text, start, end, verbs, mentions,
                          None if temp is None else float(round(temp)),
                          None if dur is None else float(dur))
    ctx.roles = roles
    ctx.context = context_features(ctx, core_of, known_verbs)
    return ctx


def context_features(ctx: SentenceContext, core_of: CoreOf | None,
                     known_verbs: frozenset | None = None) -> list[str]:
    """C(d_j): bias, words and bigrams (ingredient words folded to <ing>), verbs, cores, numbers.

    AKG cores are a back-off: with `known_verbs` given, a verb whose lemma is in it contributes its
    lemma features only (its core is still recorded in ctx.cores for the plan output).
    """
    toks = tokenize(ctx.text)
    spans = [(m.start, m.end) for m in ctx.mentions]
    words: list[str] = []
    for s, a, b in toks:
        if any(a >= x and b <= y for x, y in spans):
            if not words or words[-1] != '<ing>':
                words.append('<ing>')
        elif s[0].isdigit():
            words.append('<num>')
        else:
            words.append(s)
    feats = {'bias'}
    for w in words:
        if w not in STOP:
            feats.add('w=' + w)
    for a, b in zip(words, words[1:]):
        feats.add(f'b={a}_{b}')
    if words:
        feats.add('first=' + words[0])
    if ctx.temperature_c is not None:
        feats.add('has_temp')
    if ctx.duration_s is not None:
        feats.add('has_dur')
    if not ctx.mentions:
        feats.add('no_mention')
    elif len(ctx.mentions) > 1:
        feats.add('multi_mention')
    for k, verb in enumerate(ctx.verbs):
        lemma = (verb.get('lemma_untrimmed') or verb.get('lemma') or '').lower()
        if not lemma:
            continue
        feats.add('v=' + stem(lemma))
        if verb.get('particle'):
            feats.add(f"vp={stem(lemma)}_{verb['particle'].lower()}")
        if k == 0:
            feats.add('v0=' + stem(lemma))
        if core_of is not None:
            key = (verb.get('lemma') or lemma).lower()
            raw = _safe_core(core_of, key)
            core = normalize_core(raw)
            if core:
                ctx.cores.append((int(verb.get('index', k)), core))
                ctx.raw_cores[int(verb.get('index', k))] = str(raw)
            if known_verbs is not None and key in known_verbs:
                continue
            if core:
                feats.add('core=' + core)
                if k == 0:
                    feats.add('core0=' + core)
            else:
                feats.add('core=none')
    if not ctx.verbs:
        feats.add('no_verb')
    return sorted(feats)


def _governing_verb(ctx: SentenceContext, offset: int) -> dict | None:
    """The closest parser verb before sentence offset `offset` (the first verb if none precedes)."""
    best = None
    for verb in ctx.verbs:
        pos = int(verb.get('start', ctx.start)) - ctx.start
        if pos <= offset:
            best = verb
    return best if best is not None else (ctx.verbs[0] if ctx.verbs else None)


def _safe_core(core_of: CoreOf, lemma: str) -> str | None:
    try:
        return core_of(lemma)
    except Exception:  # a failing lookup must not break inference
        return None


# --- action descriptors D(a) ------------------------------------------------------------------------

def action_descriptors(ctx: SentenceContext, state: K.KitchenState, action: K.Action,
                       prev: tuple[K.Action, ...], start_state: K.KitchenState) -> list[str]:
    """Descriptors of appending `action` (in `state`) after `prev` within sentence `ctx`."""
    p = action.primitive
    a = action.arg
    prev_p = prev[-1].primitive if prev else '<s>'
    d = ['t=' + p, f'tr={prev_p}>{p}']
    ing = a.get('ingredient') if p != 'place' else a.get('object')
    if ing is not None and ing in state.all_ingredients:
        m = ctx.mention(ing)
        if m is None:
            # a group reference ("the dry ingredients", "the first five ingredients") or the food an
            # earlier sentence named ("Place in a large bowl."): two readings the model weighs apart
            why = 'group_ref' if any(r != 'bowl' for f in ctx.frames for r in f.refs) else 'carried'
            d.append(f'{p}:{why}')
            d.append(f'{p}:unmentioned')
            d.append(f"{p}:{why}:{'dry' if is_dry(ing) else 'wet'}")
            if any(ctx.mention(x) for x in state.unused if x != ing):
                d.append(f'{p}:unmentioned_while_others_mentioned')
            prev_ings = [x.arg.get('ingredient') for x in prev if x.primitive == p]
            prev_idx = [state.all_ingredients.index(x) for x in prev_ings
                        if x in state.all_ingredients and ctx.mention(x) is None]
            if prev_idx and state.all_ingredients.index(ing) < max(prev_idx):
                d.append(f'{p}:list_out_of_order')
        else:
            d.append(f'{p}:mentioned_{m.kind}')
            d.append(f"{p}:role={ctx.roles.get(ing, 'none')}")
            prev_pos = [ctx.mention(x.arg.get('ingredient')).start for x in prev
                        if x.arg.get('ingredient') and ctx.mention(x.arg.get('ingredient'))]
            if prev_pos and m.start < max(prev_pos):
                d.append(f'{p}:text_out_of_order')
            # which verb governs the mention: the closest verb before it
            gov = _governing_verb(ctx, m.start)
            if gov is not None:
                d.append(f"{p}:gov={stem(gov.get('lemma_untrimmed') or gov.get('lemma') or '')}")
                core = dict(ctx.cores).get(int(gov.get('index', -1)))
                if core:
                    d.append(f'{p}:govcore={core}')
        if p in K.CUT_PRIOR or p in ('peel', 'core'):
            d.append(f'{p}:ing_{"dry" if is_dry(ing) else "wet"}')
    if p == 'mix':
        mentioned_unused = [x for x in ctx.mentioned if x in start_state.unused]
        if mentioned_unused and any(x in state.unused for x in mentioned_unused):
            d.append('mix:before_mentioned_poured')
        d.append('mix:bowl_mixed' if state.bowl_mixed else 'mix:bowl_fresh')
        if len(state.bowl) == 1:
            d.append('mix:single')
    elif p == 'scrape':
        d.append('scrape:sheet_full' if state.sheet else 'scrape:sheet_empty')
        d.append('scrape:bowl_mixed' if state.bowl_mixed else 'scrape:bowl_unmixed')
    elif p == 'preheat':
        d.append('preheat:oven_on' if state.oven_temp_c is not None else 'preheat:oven_off')
        if state.sheet:
            d.append('preheat:sheet_full')
    elif p == 'bake':
        d.append('bake:oven_on' if state.oven_temp_c is not None else 'bake:oven_off')
        d.append('bake:rebake' if state.sheet_baked else 'bake:first')
        if a.get('duration_s') is None:
            d.append('bake:no_duration')
    elif p == 'grease':
        d.append('grease:bowl_full' if state.bowl else 'grease:bowl_empty')
    elif p == 'place' and ing is None:
        d.append(f"place:{a.get('object')}")
    elif p in ('cool', 'refrigerate'):
        d.append(f"{p}:obj={a.get('object')}")
        d.append(f'{p}:dur' if a.get('duration_s') is not None else f'{p}:nodur')
        d.append(f"{p}:baked" if state.sheet_baked else f"{p}:unbaked")
    elif p == 'human':
        d.append('human:with_mentions' if ctx.mentions else 'human:no_mentions')
    if any(x.primitive == p and x.signature() == action.signature() for x in prev):
        d.append('repeat')
    if p == prev_p:
        d.append('same_as_prev:' + p)
    return d


def stop_descriptors(ctx: SentenceContext, start_state: K.KitchenState, state: K.KitchenState,
                     seq: tuple[K.Action, ...]) -> list[str]:
    """Sequence-level descriptors added when the sentence's action sequence ends."""
    d = ['stop']
    if not seq:
        d.append('empty')
    types = {a.primitive for a in seq}
    d += ['has:' + t for t in sorted(types)]
    d.append(f'len={min(len(seq), 6)}')
    if seq:
        d.append('last=' + seq[-1].primitive)
    missed = [x for x in ctx.mentioned if x in start_state.unused and x in state.unused]
    if missed:
        d.append('missed_mentioned')
        d.append(f'missed_mentioned_n={min(len(missed), 3)}')
        for role in sorted({ctx.roles.get(x, 'none') for x in missed}):
            d.append(f'missed_role={role}')
    if 'human' in types and len(types) > 1:
        d.append('human_with_others')
    if state.bowl and not state.bowl_mixed and 'pour' in types:
        d.append('ends_unmixed')
    return d


#: Which neighbour features to add ('next': the next sentence's first word and mentions,
#: 'position': first/last sentence).
NEIGHBOR_FEATURES = ('next', 'position')


def add_neighbor_features(ctxs: Sequence[SentenceContext], ingredients: Sequence[str] = ()) -> None:
    """Add what the next sentence starts with / whether it names an ingredient (in place)."""
    for i, ctx in enumerate(ctxs):
        extra = set()
        if i + 1 < len(ctxs) and 'next' in NEIGHBOR_FEATURES:
            nxt = ctxs[i + 1]
            toks = [t[0] for t in tokenize(nxt.text) if t[0] not in STOP]
            if toks:
                extra.add('nf=' + toks[0])
            extra.add('next_mentions' if nxt.mentions else 'next_no_mention')
        if 'position' in NEIGHBOR_FEATURES:
            if i + 1 == len(ctxs):
                extra.add('last_sentence')
            if i == 0:
                extra.add('first_sentence')
        ctx.context = sorted(set(ctx.context) | extra)
