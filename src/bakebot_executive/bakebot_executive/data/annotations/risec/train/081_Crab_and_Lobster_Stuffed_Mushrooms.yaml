risec: train/081_Crab_and_Lobster_Stuffed_Mushrooms
title: Crab and Lobster Stuffed Mushrooms
ingredients:
- mushroom caps
- croutons
- butter
- cheese
- crabmeat
- lobster
- garlic
sentences:
- span: [3, 53]
  sha: f1006ab98b
  plan: preheat(375F)
- span: [57, 120]
  sha: 0af27ea8f3
  plan: grease
- span: [124, 186]
  sha: 64579d9560
  plan: pour(mushroom_caps)
- span: [190, 315]
  sha: ad0961593f
  plan: pour(croutons); pour(butter); pour(cheese); pour(crabmeat); pour(lobster); pour(garlic); mix
- span: [319, 371]
  sha: 82e14812e7
  plan: scrape
- span: [375, 460]
  sha: b3e2a7875a
  plan: bake(10m)
- span: [464, 522]
  sha: 16b208334b
  plan: human
