"""Beam search on a tiny hand-made model, feature functions, and a small training run."""
import json

import pytest

from bakebot_executive import beam as B
from bakebot_executive import corpus as C
from bakebot_executive import features as F
from bakebot_executive import kitchen as K
from bakebot_executive import model as M


class TinyScorer:
    """Rewards pouring mentioned ingredients, then one final mix; every other step costs."""

    def local(self, ctx, state, action, prev, start_state):
        if action.primitive == 'pour':
            return 2.0 if action.arg['ingredient'] in ctx['mentioned'] else -3.0
        if action.primitive == 'mix':
            done = not any(i in state.unused for i in ctx['mentioned'])
            return 1.0 if ctx['mix'] and done and all(p.primitive != 'mix' for p in prev) else -2.0
        return -1.0

    def stop(self, ctx, start_state, state, seq):
        return 0.0

    def options(self, ctx):
        return K.ActionOptions(mentioned=ctx['mentioned'])


def test_sentence_beam_finds_best_sequence():
    s = K.KitchenState.initial(['butter', 'sugar', 'flour'])
    ctx = {'mentioned': ('butter', 'sugar'), 'mix': True}
    best = B.sentence_beam(TinyScorer(), ctx, s, width=5, k=3)
    assert [a.primitive for a in best[0].actions][-1] == 'mix'
    assert {a.arg.get('ingredient') for a in best[0].actions if a.primitive == 'pour'} == {'butter', 'sugar'}
    assert best[0].score == pytest.approx(5.0)
    assert best[0].score >= best[1].score >= best[2].score
    assert best[0].state.bowl_mixed and best[0].state.unused == ('flour',)


def test_sentence_beam_can_choose_nothing():
    s = K.KitchenState.initial(['butter'])
    best = B.sentence_beam(TinyScorer(), {'mentioned': (), 'mix': False}, s, width=3, k=1)
    assert best[0].actions == () and best[0].score == 0.0


def test_recipe_beam_carries_state_across_sentences():
    s = K.KitchenState.initial(['butter', 'sugar'])
    ctxs = [{'mentioned': ('butter',), 'mix': False}, {'mentioned': ('butter', 'sugar'), 'mix': True}]
    hyps = B.recipe_beam(TinyScorer(), ctxs, s, width=4, sentence_width=5)
    plans = hyps[0].plans
    assert [a.primitive for a in plans[0]] == ['pour']
    # butter was used by sentence 1, so sentence 2 can only pour sugar
    assert [(a.primitive, a.arg.get('ingredient')) for a in plans[1]] == [('pour', 'sugar'), ('mix', None)]
    with pytest.raises(ValueError):
        B.sentence_beam(TinyScorer(), ctxs[0], s, width=0)


def test_world_names_and_mentions():
    assert F.world_name('200g (7 oz) butter') == 'butter'
    assert F.world_name('25g (1 oz) cocoa powder') == 'cocoa'
    assert F.world_name('50g cornflakes (or crushed weetbix)') == 'cornflakes'
    assert F.world_name('3/4 cup packed brown sugar') == 'brown_sugar'
    assert F.world_name('2 1/4 cups all-purpose flour') == 'flour'
    assert F.world_name('1 tsp bicarbonate of soda') == 'baking_soda'
    ms = F.find_mentions('Cream the butter, peanut butter and brown sugar.', ['butter', 'peanut_butter',
                                                                              'sugar', 'brown_sugar'])
    assert [m.ingredient for m in ms] == ['butter', 'peanut_butter', 'brown_sugar']
    assert F.find_mentions('Add the chips.', ['chocolate_chips'])[0].kind == 'head'
    both = F.find_mentions('Cream the butter with both sugars.', ['butter', 'sugar', 'brown_sugar'])
    assert {m.ingredient for m in both} == {'butter', 'sugar', 'brown_sugar'}
    assert F.find_mentions('Knead on a floured surface.', ['bread_flour']) == []  # no stemming of names


def test_numbers():
    assert F.temperatures_c('Bake about 15 minutes at 180°C (350°F).')[0][0] == 180
    assert F.temperatures_c('Preheat oven to 350 degrees F.')[0][0] == 177
    assert F.temperatures_c('Preheat the oven to 375.')[0][0] == 191
    assert F.temperatures_c('Add 200 g flour.') == []
    assert F.durations_s('Bake 10 to 12 minutes.')[0][0] == 600
    assert F.durations_s('Leave to rise for 1 1/2 hours.')[0][0] == 5400
    assert F.durations_s('Chill for an hour.')[0][0] == 3600


def test_context_features_use_cores_only_when_given():
    verbs = [{'index': 0, 'lemma': 'beat', 'start': 0, 'end': 4}]
    ctx = F.build_context(0, 'Beat the butter.', 0, 16, verbs, ['butter'], None)
    assert 'v=beat' in ctx.context and not any(c.startswith('core=') for c in ctx.context)
    ctx2 = F.build_context(0, 'Beat the butter.', 0, 16, verbs, ['butter'], lambda v: 'Mixing')
    assert 'core=mixing' in ctx2.context and ctx2.cores == [(0, 'mixing')]
    ctx3 = F.build_context(0, 'Beat the butter.', 0, 16, verbs, ['butter'], lambda v: 1 / 0)
    assert 'core=none' in ctx3.context  # a failing lookup is not fatal
    assert 'w=<ing>' in ctx.context  # ingredient words are folded


def test_training_learns_tiny_corpus(tmp_path):
    recipes = C.load_split('own-train')[:3]
    data = []
    for r in recipes:
        ctxs = C.gold_contexts(r, [], None)
        golds = C.gold_plans(r, ctxs)
        st = K.KitchenState.initial(r.world_ingredients)
        sents = []
        for ctx, g in zip(ctxs, golds):
            sents.append(M.TrainingSentence(ctx, st, g))
            st = K.run(st, g)
        data.append(sents)
    untrained = M.LogLinearModel()
    model = M.train(data, epochs=4, seed=1)
    assert model.n_weights() > 100

    def exact(m):
        ok = 0
        for sents in data:
            for ex in sents:
                best = B.sentence_beam(m, ex.ctx, ex.state, width=8, k=1)[0]
                ok += [a.signature() for a in best.actions] == [a.signature() for a in ex.gold]
        return ok
    assert exact(model) > exact(untrained)
    assert exact(model) >= 0.8 * sum(len(s) for s in data)
    path = tmp_path / 'w.json'
    M.save({'without_akg': model}, path, {'x': 1})
    models, meta = M.load(path)
    assert meta == {'x': 1} and models['without_akg'].n_weights() > 0
    ex = data[0][1]
    assert models['without_akg'].score_sequence(ex.ctx, ex.state, ex.gold) == \
        pytest.approx(model.score_sequence(ex.ctx, ex.state, ex.gold), abs=0.05)
    bad = tmp_path / 'bad.json'
    bad.write_text(json.dumps({'format': 'nope'}))
    with pytest.raises(ValueError):
        M.load(bad)


def test_gold_annotation_expansion():
    s = K.KitchenState.initial(['butter', 'sugar'])
    opts = K.ActionOptions(temperature_c=180, duration_s=900)
    acts = C.expand_plan('pour(butter); mix; scrape; preheat(180); bake(15m)', s, opts)
    assert [a.primitive for a in acts] == ['pour', 'mix', 'scrape', 'preheat', 'bake']
    assert acts[-1].arg == {'container': 'cookie_sheet', 'duration_s': 900, 'temperature_c': 180}
    assert C.expand_plan('preheat(350F)', s, opts)[0].arg['temperature_c'] == 177
    with pytest.raises(ValueError):
        C.expand_plan('mix', s, opts)  # empty bowl
    with pytest.raises(ValueError):
        C.expand_plan('teleport(x)', s, opts)


def test_corpus_annotations_are_valid():
    own = C.load_split('own')
    assert len(own) == 56 and any(r.name == 'afghan_biscuits' for r in own)
    assert C.check(own) == []


def test_implied_steps_scrape_preheat_and_prior_cuts():
    s = K.run(K.KitchenState.initial(['butter', 'apple']), [K.pour('butter')])
    opts = K.ActionOptions(temperature_c=180, duration_s=900)
    acts = C.expand_plan('bake(15m, 180)', s, opts)
    assert [a.primitive for a in acts] == ['scrape', 'preheat', 'bake']
    acts = C.expand_plan('dice(apple)', s, opts)
    assert [a.primitive for a in acts] == ['slice', 'julienne', 'dice']
    # nothing to bake at all: refused with a reason, not silently dropped
    with pytest.raises(ValueError, match='nothing on the cookie sheet'):
        C.expand_plan('bake(15m)', K.KitchenState.initial(['butter']), opts)
    with pytest.raises(ValueError, match='not an ingredient'):
        C.expand_plan('pour(salt)', s, opts)
