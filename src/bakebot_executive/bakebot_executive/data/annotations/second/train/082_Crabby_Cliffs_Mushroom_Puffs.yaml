risec: train/082_Crabby_Cliffs_Mushroom_Puffs
title: Crabby Cliffs Mushroom Puffs
ingredients:
- olive oil
- mushrooms
- green onions
- garlic
- cayenne pepper
- cream cheese
- crabmeat
- pastry sheet
sentences:
- span: [3, 49]
  sha: 7fed6355d5
  plan: preheat(400F)
- span: [53, 110]
  sha: b6c94f2bbc
  plan: human
- span: [114, 177]
  sha: 8db5d02602
  plan: pour(mushrooms); pour(green_onions); pour(garlic); pour(cayenne_pepper); mix
- span: [181, 214]
  sha: 57529e9cfb
  plan: human
- span: [218, 265]
  sha: 0ddd4af0e2
  plan: ''
  reason: adds nothing
- span: [269, 308]
  sha: 3fa1e37760
  plan: pour(cream_cheese); pour(crabmeat); mix
- span: [312, 395]
  sha: 57fb54c507
  plan: human
- span: [399, 441]
  sha: eb59e654c3
  plan: cut(pastry_sheet)
- span: [445, 512]
  sha: 06803b7c54
  plan: human
- span: [517, 631]
  sha: bf4ae5c0ad
  plan: human; scrape
- span: [636, 697]
  sha: dbc6abb628
  plan: bake(20m)
