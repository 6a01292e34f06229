"""Baselines of `bakebot-plan-eval`, scored on the same gold plans as the model.

* `verb_table`: raw spaCy verbs (POS VERB, lemma) through a fixed verb -> primitive table, each
  applied to the ingredients its sentence names (no grounding, no model, no AKG);
* `previous_model`: the plan inference of an earlier commit (default: the one before the RISeC
  rework), run from `git archive` of that commit in a subprocess, on the same sentences.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tarfile
import tempfile
from io import BytesIO
from pathlib import Path
from typing import Sequence

from . import features as F
from . import kitchen as K

PREVIOUS_COMMIT = 'ab09d5b'
TABLE = {'add': 'pour', 'pour': 'pour', 'combine': 'mix', 'mix': 'mix', 'stir': 'mix', 'beat': 'mix',
         'whisk': 'mix', 'blend': 'mix', 'cream': 'mix', 'fold': 'mix', 'preheat': 'preheat',
         'bake': 'bake', 'grease': 'grease', 'cut': 'cut', 'chop': 'cut', 'slice': 'slice',
         'dice': 'dice', 'peel': 'peel', 'drain': 'drain', 'sprinkle': 'sprinkle', 'cool': 'cool',
         'refrigerate': 'refrigerate', 'chill': 'refrigerate', 'spread': 'scrape', 'spoon': 'scrape'}


def verb_table_plan(nlp, text: str, names: Sequence[str], state: K.KitchenState,
                    temp: float | None, dur: float | None) -> tuple[K.Action, ...]:
    """Each spaCy VERB in order -> its table primitive on the sentence's ingredients (else human)."""
    mentioned = [m.ingredient for m in F.find_mentions(text, names)]
    out: list[K.Action] = []
    st = state
    for tok in nlp(text):
        if tok.pos_ != 'VERB':
            continue
        p = TABLE.get(tok.lemma_.lower(), 'human')
        if p in ('pour', 'mix'):
            acts = [K.pour(x) for x in mentioned if x in st.unused] + ([K.mix()] if p == 'mix' else [])
        elif p == 'preheat':
            acts = [K.preheat(temp)] if temp else []
        elif p == 'bake':
            acts = [K.bake(st, dur, temp)]
        elif p in ('cut', 'slice', 'dice', 'peel', 'drain'):
            acts = [K.ingredient_op(p, x) for x in mentioned]
        elif p == 'sprinkle':
            acts = [K.sprinkle(st, x) for x in mentioned]
        elif p in ('cool', 'refrigerate'):
            acts = [K.cool(st, p, dur)]
        elif p == 'grease':
            acts = [K.grease()]
        elif p == 'scrape':
            acts = [K.scrape()]
        else:
            acts = [K.human()]
        for a in acts:
            if K.applicable(st, a) and not (a.primitive == 'human' and out and out[-1].primitive == 'human'):
                st = K.apply(st, a)
                out.append(a)
    return tuple(out)


def previous_model_plans(recipes: list[dict], commit: str = PREVIOUS_COMMIT,
                         repo: Path | None = None) -> list[list[list]] | str:
    """Per recipe, per sentence, the action signatures the executive of `commit` infers (or why not).

    `recipes`: [{'ingredients': [world names], 'sentences': [text, ...]}].
    """
    repo = repo or Path(__file__).resolve().parents[3]
    try:
        blob = subprocess.run(['git', '-C', str(repo), 'archive', commit, 'src/bakebot_executive'],
                              check=True, capture_output=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        return f'cannot read commit {commit}: {e}'
    with tempfile.TemporaryDirectory() as tmp:
        tarfile.open(fileobj=BytesIO(blob)).extractall(tmp)
        pkg = Path(tmp) / 'src' / 'bakebot_executive'
        script = r'''
import json, sys
from bakebot_executive import corpus as C, inference as I, cli
from bakebot_executive import features as F
data = json.load(sys.stdin)
inf = I.PlanInferencer.load_default()
core_of = I.default_core_of()[0]
out = []
for r in data:
    rec = C.Recipe('x', 'x', [n.replace('_', ' ') for n in r['ingredients']],
                   [C.GoldSentence(t, '') for t in r['sentences']], 'test')
    names = r['ingredients']
    verbs = I.parse(rec.text, None)[0].get('verbs') or []
    vs = [dict(v, index=v.get('index', i)) for i, v in enumerate(verbs)]
    ctxs = []
    for i, (s, (a, b)) in enumerate(zip(rec.sentences, rec.spans())):
        sv = [v for v in vs if a <= int(v.get('start', -1)) < b]
        ctxs.append(F.build_context(i, s.text, a, b, sv, names, core_of, inf.known_verbs('with_akg')))
    F.add_neighbor_features(ctxs)
    plan = inf.decode(ctxs, names, 'with_akg')
    out.append([[list(map(str, a.action.signature())) for a in s.actions] for s in plan.sentences])
print(json.dumps(out))
'''
        env = dict(os.environ, PYTHONPATH=f'{pkg}{os.pathsep}' + os.environ.get('PYTHONPATH', ''))
        proc = subprocess.run([sys.executable, '-c', script], input=json.dumps(recipes), env=env,
                              capture_output=True, text=True)
        if proc.returncode != 0:
            return f'previous model failed: {proc.stderr.strip().splitlines()[-1:]}'
        return json.loads(proc.stdout)
