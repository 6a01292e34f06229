"""The annotated recipe corpus (data/annotations/{train,test}/*.yaml) and its gold action sequences.

Format (one YAML file per recipe, see data/annotations/README.md):

    title: Afghan Biscuits
    source: BakeBot Fig. 4
    ingredients: ["200g (7 oz) butter", ...]
    sentences:
      - text: Soften butter.
        plan: pour(butter); mix

`plan` is a ';'-separated list of primitives written as in BakeBot Fig. 4; arguments that follow
from the kitchen state (bowl, sheet, oven temperature of bake, cool target) are derived by
replaying the plan through `kitchen`, so gold and predicted actions are built the same way.
"""
from __future__ import annotations

import hashlib
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import yaml

from . import features as F
from . import kitchen as K

DATA_DIR = Path(__file__).resolve().parent / 'data'
ANNOTATIONS = DATA_DIR / 'annotations'


@dataclass
class GoldSentence:
    text: str
    plan: str
    reason: str = ''                        # why an empty plan is empty ("yield", "note", ...)
    span: tuple[int, int] | None = None     # RISeC: offsets of the sentence in the source text


@dataclass
class Recipe:
    """One annotated recipe."""

    name: str
    title: str
    ingredients: list[str]
    sentences: list[GoldSentence]
    split: str
    names: list[str] | None = None          # world names given directly (RISeC: no ingredient lines)
    source: str = ''                        # RISeC: '<split>/<file stem>' of the source text

    @property
    def world_ingredients(self) -> list[str]:
        if self.names is not None:
            return list(self.names)
        return F.ingredient_names(self.ingredients)

    @property
    def text(self) -> str:
        """The instructions as one text (sentences joined by single spaces)."""
        return ' '.join(s.text for s in self.sentences)

    def spans(self) -> list[tuple[int, int]]:
        out, pos = [], 0
        for s in self.sentences:
            out.append((pos, pos + len(s.text)))
            pos += len(s.text) + 1
        return out


def world_name_of(name: str) -> str:
    """An annotation's ingredient name as a world name ("brown sugar" -> "brown_sugar")."""
    return '_'.join(str(name).strip().lower().split())


def sentence_sha(text: str) -> str:
    """Short content hash that ties a RISeC annotation to its sentence (the text is not stored)."""
    return hashlib.sha1(text.strip().encode('utf-8')).hexdigest()[:10]


def risec_sentences(text: str) -> list[tuple[int, int, str]]:
    """(start, end, sentence) of a RISeC instruction text: one numbered line "3) ..." per sentence."""
    out, pos = [], 0
    for line in text.splitlines(keepends=True):
        body = line.rstrip('\r\n')
        m = re.match(r'\s*(?:\d+\)\s*)?', body)
        a = pos + m.end()
        b = pos + len(body.rstrip())
        if b > a:
            out.append((a, b, text[a:b]))
        pos += len(line)
    return out


def risec_dir(explicit: str | os.PathLike | None = None) -> Path | None:
    """The RISeC folder (with train/ and dev/): the argument, else $BAKEBOT_RISEC_DIR."""
    d = explicit or os.environ.get('BAKEBOT_RISEC_DIR')
    return Path(d) if d else None


def load_recipe(path: Path, split: str = '', risec: str | os.PathLike | None = None) -> Recipe:
    """One annotation file; a RISeC one (`risec: dev/<stem>`) takes its text from the RISeC folder."""
    data = yaml.safe_load(Path(path).read_text())
    if not isinstance(data, dict) or 'sentences' not in data:
        raise ValueError(f'{path}: not an annotated recipe')
    source = str(data.get('risec') or '')
    names = None
    if source:
        root = risec_dir(risec)
        if root is None:
            raise FileNotFoundError(f'{path} annotates RISeC {source}: give the RISeC folder '
                                    '(--risec DIR or BAKEBOT_RISEC_DIR)')
        raw = (root / f'{source}.txt').read_text(encoding='utf-8')
        names = [world_name_of(x) for x in data.get('ingredients') or []]
        sents = []
        for s in data['sentences']:
            a, b = (int(x) for x in s['span'])
            text = raw[a:b]
            if s.get('sha') and sentence_sha(text) != s['sha']:
                raise ValueError(f'{path}: span {a}-{b} does not hold the annotated sentence '
                                 f'(sha {s["sha"]} != {sentence_sha(text)}); is this RISeC?')
            sents.append(GoldSentence(text.strip(), str(s.get('plan') or '').strip(),
                                      str(s.get('reason') or ''), (a, b)))
    else:
        sents = [GoldSentence(str(s['text']).strip(), str(s.get('plan') or '').strip(),
                              str(s.get('reason') or '')) for s in data['sentences']]
    return Recipe(Path(path).stem, str(data.get('title', Path(path).stem)),
                  [str(x) for x in data.get('ingredients', [])], sents, split, names, source)


#: Which annotation folders make up each split ('own': written here; 'risec': RISeC texts).
SPLITS = {
    'train': ('own/train', 'own/test', 'risec/train'),
    'test': ('risec/dev',),
    'own': ('own/train', 'own/test'),
    'own-train': ('own/train',), 'own-test': ('own/test',),
    'risec-train': ('risec/train',), 'risec-dev': ('risec/dev',),
}


def load_split(split: str, root: Path = ANNOTATIONS, risec: str | os.PathLike | None = None,
               skip_missing_risec: bool = False) -> list[Recipe]:
    """All recipes of `split` (see SPLITS, or a folder under the annotations), sorted by file name.

    With `skip_missing_risec`, RISeC folders are left out when no RISeC text folder is known.
    """
    folders = SPLITS.get(split, (split,))
    out: list[Recipe] = []
    for folder in folders:
        if folder.startswith('risec') and skip_missing_risec and risec_dir(risec) is None:
            continue
        files = sorted((Path(root) / folder).glob('*.yaml'))
        out += [load_recipe(f, split, risec) for f in files]
    if not out:
        raise FileNotFoundError(f'no annotated recipes for split {split!r} under {root}')
    return out


_CALL = re.compile(r'^\s*([a-z_]+)\s*(?:\((.*)\))?\s*$')


def parse_temperature(text: str) -> float:
    """'180' / '180C' -> 180.0 degC; '350F' / '350' -> 177 degC (a bare number >= 250 is F)."""
    m = re.fullmatch(r'\s*(\d+(?:\.\d+)?)\s*([cf]?)\s*', text, re.I)
    if not m:
        raise ValueError(f'bad temperature {text!r}')
    v = float(m.group(1))
    unit = m.group(2).lower() or ('f' if v >= 250 else 'c')
    return float(round((v - 32) * 5 / 9)) if unit == 'f' else v


def parse_duration(text: str) -> float:
    """'900' seconds, '15m' / '15min' minutes, '1h' hours."""
    m = re.fullmatch(r'\s*(\d+(?:\.\d+)?)\s*(s|m|min|h)?\s*', text, re.I)
    if not m:
        raise ValueError(f'bad duration {text!r}')
    unit = (m.group(2) or 's').lower()
    return float(m.group(1)) * {'s': 1, 'm': 60, 'min': 60, 'h': 3600}[unit]


def expand_plan(plan: str, state: K.KitchenState, options: K.ActionOptions) -> tuple[K.Action, ...]:
    """Turn 'pour(butter); mix' into Actions valid in `state` (ValueError if not)."""
    actions: list[K.Action] = []
    st = state
    for item in [p for p in plan.split(';') if p.strip()]:
        m = _CALL.match(item)
        if not m:
            raise ValueError(f'bad plan item {item!r}')
        name, raw = m.group(1), [x.strip() for x in (m.group(2) or '').split(',') if x.strip()]
        a = _build(name, raw, st, options)
        steps = K.with_implied(st, a)
        if not steps:
            raise ValueError(f'{item.strip()}: {K.why_not(st, a)}')
        for step in steps:
            st = K.apply(st, step)
            actions.append(step)
    return tuple(actions)


def _build(name: str, raw: list[str], st: K.KitchenState, options: K.ActionOptions) -> K.Action:
    if name == 'pour':
        return K.pour(raw[0])
    if name == 'mix':
        return K.mix()
    if name == 'scrape':
        return K.scrape()
    if name == 'preheat':
        return K.preheat(parse_temperature(raw[0]))
    if name == 'bake':
        dur = parse_duration(raw[0]) if raw else None
        temp = parse_temperature(raw[1]) if len(raw) > 1 else options.temperature_c
        return K.bake(st, dur, temp)
    if name == 'grease':
        return K.grease()
    if name in K.INGREDIENT_ONLY:
        return K.ingredient_op(name, raw[0])
    if name == 'sprinkle':
        return K.sprinkle(st, raw[0])
    if name == 'place':
        return K.place(raw[0], raw[1] if len(raw) > 1 else K.TABLE)
    if name in ('cool', 'refrigerate'):
        return K.cool(st, name, parse_duration(raw[0]) if raw else None)
    if name == 'wait':
        return K.wait(parse_duration(raw[0]))
    if name == 'human':
        h = options.human or {}
        return K.human(h.get('instruction', ''), h.get('verb', ''), h.get('reason', ''))
    raise ValueError(f'unknown primitive {name!r}')


def check(recipes: Sequence[Recipe]) -> list[str]:
    """Problems in the annotations (ingredient names not in the list, inapplicable actions)."""
    problems = []
    for r in recipes:
        names = r.world_ingredients
        st = K.KitchenState.initial(names)
        for i, s in enumerate(r.sentences):
            ctx = F.build_context(i, s.text, 0, len(s.text), [], names, None)
            try:
                acts = expand_plan(s.plan, st, ctx.options())
                st = K.run(st, acts)
            except (ValueError, IndexError, KeyError) as e:
                problems.append(f'{r.split}/{r.name} sentence {i} ({s.text!r}): {e} [ingredients {names}]')
                break
    return problems


def gold_contexts(recipe: Recipe, verbs: Sequence[dict], core_of=None,
                  known_verbs: frozenset | None = None) -> list[F.SentenceContext]:
    """Sentence contexts on the gold sentence spans of `recipe.text`, with the parser's `verbs`
    (parsed from `recipe.text`) assigned to the sentence containing their start offset."""
    names = recipe.world_ingredients
    out = []
    vs = [dict(v, index=v.get('index', i)) for i, v in enumerate(verbs)]
    for i, (s, (a, b)) in enumerate(zip(recipe.sentences, recipe.spans())):
        sv = [v for v in vs if a <= int(v.get('start', -1)) < b]
        out.append(F.build_context(i, s.text, a, b, sv, names, core_of, known_verbs))
    return out   # the caller grounds them (inference.prepare) and adds the neighbour features


def gold_plans(recipe: Recipe, ctxs: Sequence[F.SentenceContext]) -> list[tuple[K.Action, ...]]:
    """The expanded gold action sequence of each sentence (replayed from the initial state)."""
    st = K.KitchenState.initial(recipe.world_ingredients)
    out = []
    for s, ctx in zip(recipe.sentences, ctxs):
        acts = expand_plan(s.plan, st, ctx.options())
        st = K.run(st, acts)
        out.append(acts)
    return out
