"""Sentence evidence (noun readings, particles, light verbs, object senses), non-actions and Unicode contexts."""
import pytest


@pytest.mark.parametrize('verb,obj,ctx,core,group', [
    ('reduce', 'heat', 'Bring to a boil and reduce heat to low.', 'Cook and cool', 'Heat control'),
    ('lower', 'the heat', 'Lower the heat and simmer.', 'Cook and cool', 'Heat control'),
    ('lower', 'basket', 'Slowly lower basket into hot oil.', 'Pick and place', 'Placing'),
    ('increase', 'heat', 'Remove the lid, and increase heat to medium-high.', 'Cook and cool', 'Heat control'),
    ('turn', 'oven', 'Turn off oven.', 'Cook and cool', 'Heat control'),
    ('turn', 'the oven', 'Turn the oven off and leave the door closed.', 'Cook and cool', 'Heat control'),
    ('turn', 'the chicken', 'Turn the chicken once.', 'Pick and place', 'Pick and place'),
    ('give', 'it a stir', 'Add the peas and give it a stir.', 'Mixing', 'Stirring'),
    ('store', '', 'Store, covered, in the refrigerator.', 'Cook and cool', 'Refrigerating'),
    ('store', '', 'Store in an airtight container.', 'Pick and place', 'Storing'),
    ('stir', 'beef', 'In a large bowl, stir together beef, egg, and milk.', 'Mixing', 'Stirring'),
    ('flip', '', 'Cook until golden, then flip.', 'Pick and place', 'Flipping'),
    ('line', 'a baking sheet', 'Line a baking sheet with parchment paper.', 'Preparing', 'Lining'),
    ('pulse', '', 'Pulse for a few seconds to mix.', 'Mixing', 'Blending'),
    ('shake', '', 'Seal the bag and shake to coat.', 'Mixing', 'Shaking'),
    ('zest', 'the lemon', 'Zest the lemon.', 'Cutting', 'Grating'),
    ('crimp', 'edges', 'Crimp edges.', 'Preparing', 'Shaping'),
    ('coat', 'each piece', 'Coat each piece with crumbs.', 'Preparing', 'Coating'),
    ('baste', '', 'Baste with sauce while baking.', 'Preparing', 'Spreading'),
    ('frost', '', 'Cool and frost with icing.', 'Preparing', 'Spreading'),
    ('portion', 'the dough', 'Portion the dough onto the sheet.', 'Pick and place', 'Portioning'),
])
def test_sentence_decides(reasoner, verb, obj, ctx, core, group):
    res = reasoner.resolve(verb, obj, ctx)
    assert res.ok and res.match_kind == 'direct', res.explanation
    assert (res.action_core, res.action_group) == (core, group), res.explanation


@pytest.mark.parametrize('verb,ctx', [
    ('extract', 'Add the vanilla extract and stir.'), ('zest', 'Stir in the lemon zest.'),
    ('rack', 'Adjust oven rack to the middle.'), ('egg', 'Brush with the egg.'),
])
def test_noun_readings_are_none(reasoner, verb, ctx):
    res = reasoner.resolve(verb, '', ctx)
    assert res.ok and res.match_kind == 'none' and 'noun' in res.explanation


@pytest.mark.parametrize('verb,ctx,group', [
    ('combine', 'In a medium bowl combine apples, blueberries, sugar and the spice; set aside.', 'Adding'),
    ('stir', 'In another medium bowl stir together the flour, salt and spice.', 'Stirring'),
    ('whisk', 'Preheat the oven. In a large bowl whisk the eggs with the milk.', 'Whisking'),
    ('mix', 'Using a wooden spoon mix the flour into the butter.', 'Mixing'),
])
def test_a_verb_after_a_clause_opening_phrase_is_an_action(reasoner, verb, ctx, group):
    """'bowl' before the verb closes 'In a medium bowl': the verb starts the clause (RISeC batch runs
    handed every such "In a bowl combine ..." to a person as having no action core)."""
    res = reasoner.resolve(verb, '', ctx)
    assert res.ok and res.match_kind == 'direct' and res.action_core == 'Mixing', res.explanation
    assert res.action_group == group, res.explanation


@pytest.mark.parametrize('verb', ['leave', 'keep', 'stop', 'sit', 'hold', 'avoid', 'stand', 'rest', 'proof', 'subtract'])
def test_non_actions_are_none(reasoner, verb):
    res = reasoner.resolve(verb, '', 'Let it ' + verb + ' for 10 minutes.')
    assert res.ok and res.match_kind == 'none' and 'not an action' in res.explanation
    # the class says why: waiting verbs are carried out by waiting (the executive's wait primitive)
    waiting = {'leave', 'sit', 'stand', 'rest', 'proof'}
    assert res.non_action == ('Waiting' if verb in waiting else res.non_action) and res.non_action


def test_an_action_or_a_noun_reading_has_no_non_action_class(reasoner):
    assert reasoner.resolve('bake', '', 'Bake for 10 minutes.').non_action == ''
    assert reasoner.resolve('blorp', '', 'Blorp for 10 minutes.').non_action == ''
    assert reasoner.resolve('rise', '', 'Let rise until doubled.').non_action == 'Waiting'


def test_unicode_context_is_normalised(reasoner):
    res = reasoner.resolve('bake', '', 'Bake at 350°F for 1½ hours – “until golden”, then let cool’.')
    assert res.ok and res.action_group == 'Baking'
    assert res.parameter('temperature_c').numeric == pytest.approx(176.7, abs=0.1)
    assert res.parameter('duration').numeric == pytest.approx(5400.0)


@pytest.mark.parametrize('ctx,why', [('Bake\x00 now', 'control'), ('Bake \ufffd\ufffd', 'binary'),
                                     ('Bake \ue000 now', 'binary')])
def test_garbage_context_is_refused(reasoner, ctx, why):
    res = reasoner.resolve('bake', '', ctx)
    assert not res.ok and why in res.error


def test_verbs_stay_strict(reasoner):
    assert not reasoner.resolve('搅拌').ok
