risec: train/086_Garlic_Crab_Artichoke_Dip
title: Garlic Crab Artichoke Dip
ingredients:
- mayonnaise
- sour cream
- soup mix
- artichoke hearts
- cheese
- crab meat
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 167]
  sha: 22e669cda8
  plan: pour(mayonnaise); pour(sour_cream); pour(soup_mix); pour(artichoke_hearts); pour(cheese); pour(crab_meat);
    mix
- span: [171, 201]
  sha: bb7a6f94df
  plan: bake(30m)
- span: [205, 223]
  sha: 4615e590a1
  plan: human
