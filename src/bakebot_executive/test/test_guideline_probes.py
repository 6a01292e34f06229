"""Plans of sentences written here to the annotation guidelines (data/annotations/GUIDELINES.md), one
per rule of its tables: additions, combining verbs, moves into the pan, the oven, cuts and other ops of
an ingredient in its own bowl, sprinkles, set-aside, cooling and waits, person's steps, group
references, and sentences that are not instructions. Web-style phrasing, baking and stove recipes.

None of these sentences is in a corpus the model trains on, so they check that the rules generalise
beyond the annotated recipes; each row is (ingredient list, sentences before, the sentence, its plan in
`bakebot-plan`'s short form, a person's step written `human`).
"""
import pytest

from bakebot_executive.cli import plan_text, short

PROBES = [
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Fill the muffin cups two-thirds full.', ['scrape()']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Transfer to a greased baking dish.', ['scrape()']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Spread the batter evenly in the prepared pan.', ['scrape()']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Press the dough into the bottom of the pan.', ['scrape()']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Scoop the batter into the cups.', ['scrape()']),
    (['onion', 'butter'], '', 'Put the onion in a saucepan.', ['pour(onion, bowl)']),
    (['onion', 'butter'], '', 'Place the butter in a large pot.', ['pour(butter, bowl)']),
    (['potatoes', 'oil', 'salt'], '', 'Toss the potatoes with the oil.', ['pour(potatoes, bowl)', 'pour(oil, bowl)', 'mix(bowl)']),
    (['flour', 'milk'], 'Put the flour in a bowl.', 'Pour the milk over the flour mixture.', ['pour(milk, bowl)']),
    (['eggs', 'sugar'], '', 'Beat the eggs.', ['pour(eggs, bowl)', 'mix(bowl)']),
    (['eggs', 'sugar'], '', 'Whisk in the sugar.', ['pour(sugar, bowl)', 'mix(bowl)']),
    (['eggs', 'sugar'], 'Beat the eggs.', 'Add the sugar and whip until stiff.', ['pour(sugar, bowl)', 'mix(bowl)']),
    (['butter', 'sugar', 'eggs'], '', 'Cream the butter with the sugar, then beat in the eggs.', ['pour(butter, bowl)', 'pour(sugar, bowl)', 'mix(bowl)', 'pour(eggs, bowl)', 'mix(bowl)']),
    (['strawberries', 'sugar', 'lemon juice'], '', 'Puree the strawberries in a blender.', ['pour(strawberries, bowl)', 'mix(bowl)']),
    (['flour', 'sugar'], '', 'Preheat the oven to 190 degrees C.', ['preheat(190 °C)']),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into a pan.', 'Bake at 350 degrees F for 1 hour.', ['preheat(177 °C)', 'bake(sheet, 60 min)']),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into a pan.', 'Roast until golden.', ['bake(sheet)']),
    (['flour', 'sugar'], '', 'Lightly grease a 9 inch square pan.', ['grease()']),
    (['flour', 'sugar'], '', 'Line a baking sheet with parchment paper.', ['grease()']),
    (['flour', 'sugar'], '', 'Spray a loaf pan with cooking spray.', ['grease()']),
    (['carrots', 'onion'], '', 'Chop the carrots.', ['cut(carrots)']),
    (['carrots', 'onion'], '', 'Mince the onion.', ['cut(onion)']),
    (['carrots', 'onion'], '', 'Cut the carrots into matchsticks.', ['slice(carrots)', 'julienne(carrots)']),
    (['carrots', 'onion'], '', 'Cube the carrots.', ['slice(carrots)', 'julienne(carrots)', 'dice(carrots)']),
    (['apples', 'sugar'], '', 'Cut the apples in half.', ['halve(apples)']),
    (['apples', 'sugar'], '', 'Quarter the apples.', ['halve(apples)', 'quarter(apples)']),
    (['apples', 'sugar'], '', 'Pare and core the apples.', ['peel(apples)', 'core(apples)']),
    (['cherries', 'sugar'], '', 'Pit the cherries.', ['core(cherries)']),
    (['beans', 'onion'], '', 'Rinse and drain the beans.', ['drain(beans)']),
    (['pasta', 'cheese'], '', 'Cook the pasta until al dente; drain.', ['human', 'drain(pasta)']),
    (['beef', 'onion'], '', 'Brown the beef in a skillet; drain off the fat.', ['human', 'drain(beef)']),
    (['flour', 'sugar', 'nuts'], 'Mix the flour and sugar. Pour into a pan.', 'Scatter the nuts over the top.', ['sprinkle(cookie_sheet, nuts)']),
    (['soup', 'salt', 'pepper'], 'Pour the soup into a pot.', 'Season with salt and pepper.', ['sprinkle(mixing_bowl, salt)', 'sprinkle(mixing_bowl, pepper)']),
    (['flour', 'sugar', 'butter'], 'Mix the flour and sugar. Pour into a pan.', 'Dot with butter.', ['sprinkle(cookie_sheet, butter)']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Set aside.', ['place(table, mixing_bowl)']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Reserve the mixture.', ['place(table, mixing_bowl)']),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into a pan. Bake for 30 minutes.', 'Let cool on a wire rack.', ['cool(cookie_sheet)']),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into a pan. Bake for 30 minutes.', 'Cool in the pan for 10 minutes.', ['cool(10 min, cookie_sheet)']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Chill the dough overnight.', ['refrigerate(480 min, mixing_bowl)']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Freeze for 2 hours.', ['refrigerate(120 min, mixing_bowl)']),
    (['flour', 'yeast'], 'Mix the flour and yeast.', 'Let rise for 1 hour.', ['wait(60 min)']),
    (['flour', 'yeast'], 'Mix the flour and yeast.', 'Let rise until doubled.', ['human']),
    (['beans', 'water'], '', 'Soak the beans for 8 hours.', ['wait(480 min)']),
    (['chocolate', 'butter'], '', 'Melt the chocolate and butter together.', ['human']),
    (['milk', 'sugar'], '', 'Heat the milk in a saucepan until simmering.', ['human']),
    (['flour', 'yeast'], 'Mix the flour and yeast.', 'Knead the dough for 10 minutes.', ['human']),
    (['flour', 'yeast'], 'Mix the flour and yeast.', 'Punch down the dough and shape into a loaf.', ['human']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Shape into balls and place on the baking sheet.', ['human', 'scrape()']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Roll the dough out and cut into rounds.', ['human']),
    (['cheese', 'bread'], '', 'Grate the cheese.', ['human']),
    (['lemon', 'sugar'], '', 'Zest the lemon.', ['human']),
    (['bananas', 'sugar'], '', 'Mash the bananas.', ['human']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Cover with plastic wrap.', ['human']),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into a pan. Bake for 30 minutes.', 'Frost the cooled cake.', ['human']),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into a pan. Bake for 30 minutes.', 'Slice the loaf and serve.', ['human']),
    (['chicken', 'flour'], '', 'Dredge the chicken in the flour.', ['human']),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into a pan. Bake for 30 minutes.', 'Remove from the oven.', []),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into a pan. Bake for 30 minutes.', 'Turn off the oven.', ['human']),
    (['flour', 'sugar'], '', 'Makes 2 dozen.', []),
    (['flour', 'sugar'], '', 'Do not overmix.', []),
    (['flour', 'sugar'], '', 'The dough will be sticky.', []),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into a pan. Bake for 30 minutes.', 'Serve warm.', ['human']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Bring to a boil, then remove from heat and let cool completely.', ['human', 'cool(mixing_bowl)']),
    (['flour', 'sugar'], 'Mix the flour and sugar.', 'Cover and refrigerate for at least 2 hours.', ['human', 'refrigerate(120 min, mixing_bowl)']),
    (['flour', 'baking soda', 'salt', 'butter', 'eggs', 'milk'], '', 'Whisk together the dry ingredients.', ['pour(flour, bowl)', 'pour(baking_soda, bowl)', 'pour(salt, bowl)', 'mix(bowl)']),
    (['flour', 'baking soda', 'salt', 'butter', 'eggs', 'milk'], 'Whisk together the dry ingredients.', 'Stir in the wet ingredients.', ['pour(butter, bowl)', 'pour(eggs, bowl)', 'pour(milk, bowl)', 'mix(bowl)']),
    (['flour', 'baking soda', 'salt', 'butter', 'eggs', 'milk'], 'Mix the flour and salt.', 'Add the remaining ingredients and stir well.', ['pour(baking_soda, bowl)', 'pour(butter, bowl)', 'pour(eggs, bowl)', 'pour(milk, bowl)', 'mix(bowl)']),
    (['flour', 'sugar', 'eggs'], 'Mix the flour and sugar. Add the eggs.', 'Beat it well.', ['mix(bowl)']),
    (['flour', 'sugar', 'eggs'], 'Mix the flour and sugar.', 'If desired, add the eggs.', ['pour(eggs, bowl)']),
    (['rum', 'lime juice', 'sugar'], '', 'Combine the rum, lime juice and sugar in a cocktail shaker; shake well.', ['pour(rum, bowl)', 'pour(lime_juice, bowl)', 'pour(sugar, bowl)', 'mix(bowl)', 'mix(bowl)']),
    (['rum', 'lime juice', 'sugar'], 'Combine the rum, lime juice and sugar in a cocktail shaker.', 'Strain into glasses and serve.', ['human']),
    (['apples', 'sugar', 'lemon juice'], '', 'Peel, core and slice the apples.', ['peel(apples)', 'core(apples)', 'slice(apples)']),
    (['flour', 'sugar', 'eggs'], 'Mix the flour and sugar.', 'Gradually add the eggs, beating well after each addition.', ['pour(eggs, bowl)', 'mix(bowl)']),
    (['oil', 'onion', 'garlic'], 'Heat the oil in a large skillet over medium heat.', 'Add the onion and cook until soft, about 5 minutes.', ['pour(onion, bowl)', 'human']),
    (['oil', 'onion', 'garlic'], 'Heat the oil in a large skillet over medium heat. Add the onion and cook until soft.', 'Stir in the garlic and cook 1 minute more.', ['pour(garlic, bowl)', 'mix(bowl)', 'human']),
    (['vodka', 'lime juice', 'cranberry juice'], 'Combine the vodka, lime juice and cranberry juice in a cocktail shaker.', 'Shake well and strain into a chilled glass.', ['mix(bowl)', 'human']),
    (['onion', 'celery'], '', 'Dice the onion and celery.', ['slice(onion)', 'julienne(onion)', 'dice(onion)', 'slice(celery)', 'julienne(celery)', 'dice(celery)']),
    (['flour', 'sugar'], 'Mix the flour and sugar. Pour into the prepared pan. Bake for 30 minutes.', 'Allow to cool in pan for 10 minutes, then turn out onto a wire rack to cool completely.', ['cool(10 min, cookie_sheet)', 'human', 'cool(cookie_sheet)']),
    (['flour', 'sugar', 'cheese'], 'Mix the flour and sugar. Pour into the prepared pan. Bake for 30 minutes.', 'Sprinkle the cheese evenly over the top, and return to the oven for 5 minutes, until the cheese is melted.', ['sprinkle(cookie_sheet, cheese)', 'bake(sheet, 5 min)']),
    (['soup', 'parsley'], 'Pour the soup into a pot.', 'Garnish with fresh parsley and serve immediately.', ['sprinkle(mixing_bowl, parsley)', 'human']),
    (['potatoes', 'butter', 'milk', 'salt'], 'Boil the potatoes.', 'Drain, and mash with butter and milk.', ['drain(potatoes)', 'human']),
    (['tomatoes', 'onion', 'cilantro', 'lime juice', 'salt'], '', 'In a medium bowl, mix together tomatoes, onion, cilantro, lime juice and salt.', ['pour(tomatoes, bowl)', 'pour(onion, bowl)', 'pour(cilantro, bowl)', 'pour(lime_juice, bowl)', 'pour(salt, bowl)', 'mix(bowl)']),
    # purposes ("to form a dough", "by whisking"), a food that lines the vessel, soaking, scraping the
    # bowl down, arranging away from the dish, the food of two sentences back
    (['flour', 'sugar', 'butter', 'water'], 'Mix the flour and sugar.', 'Stir in the butter and water to form a soft dough.', ['pour(butter, bowl)', 'pour(water, bowl)', 'mix(bowl)']),
    (['flour', 'salt', 'chicken'], 'Mix the flour and salt.', 'Add the chicken and toss to coat.', ['pour(chicken, bowl)', 'mix(bowl)']),
    (['oil', 'vinegar', 'mustard'], '', 'Make the dressing by whisking the oil, vinegar and mustard.', ['pour(oil, bowl)', 'pour(vinegar, bowl)', 'pour(mustard, bowl)', 'mix(bowl)']),
    (['cumin', 'black pepper', 'beans'], 'Put the beans in a pot.', 'Add the cumin and ground black pepper.', ['pour(cumin, bowl)', 'pour(black_pepper, bowl)']),
    (['apples', 'flour', 'sugar', 'milk'], 'Arrange the apples in a buttered baking dish. Mix the flour, sugar and milk.', 'Pour the batter over the apples.', ['scrape()']),
    (['pastry', 'apples', 'sugar'], 'Mix the apples and sugar.', 'Spoon the filling into the pastry lined tin.', ['scrape()']),
    (['raisins', 'water', 'flour'], '', 'Let the raisins soak in water for 10 minutes, then drain.', ['wait(10 min)', 'drain(raisins)']),
    (['butter', 'sugar'], 'Beat the butter and sugar.', 'Scrape down the sides of the bowl.', ['human']),
    (['butter', 'sugar'], 'Beat the butter and sugar.', 'Scrape down the bowl now and then.', ['human']),
    (['strawberries', 'cream'], 'Whip the cream.', 'Arrange the strawberries in a ring.', ['human']),
    (['potatoes', 'butter'], 'Boil the potatoes until tender. Drain and cool.', 'Put in a large bowl and mash with a fork.', ['pour(potatoes, bowl)', 'human']),
    # a continued verb ("Continue to boil"), sentences that describe ("There should be ...")
    (['sugar', 'water'], 'Put the sugar and water in a saucepan.', 'Continue to boil for 5 minutes.', ['human']),
    (['flour', 'butter', 'sugar'], 'Mix the flour and sugar.', 'Continue stirring until smooth.', ['mix(bowl)']),
    (['flour', 'butter', 'sugar'], 'Mix the flour and sugar. Add the butter.', 'Continue beating for 3 minutes.', ['mix(bowl)']),
    (['flour', 'butter'], 'Rub the butter into the flour.', 'There should be no lumps of butter left.', []),
    (['flour', 'butter'], 'Rub the butter into the flour.', 'Preparation of the dough takes ten minutes.', []),
]


@pytest.mark.parametrize('ingredients,before,sentence,expected', PROBES,
                         ids=[p[2][:60] for p in PROBES])
def test_sentence_follows_the_guidelines(ingredients, before, sentence, expected):
    plan = plan_text(f'{before} {sentence}'.strip(), ingredients=ingredients)
    got = ['human' if a.primitive == 'human' else short(a) for a in plan.sentences[-1].actions]
    assert got == expected
