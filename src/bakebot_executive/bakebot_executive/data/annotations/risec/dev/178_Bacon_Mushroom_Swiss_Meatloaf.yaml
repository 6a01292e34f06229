risec: dev/178_Bacon_Mushroom_Swiss_Meatloaf
title: Bacon Mushroom Swiss Meatloaf
ingredients:
- bacon
- onions
- mushrooms
- beef
- egg
- milk
- swiss cheese
- cornflake crumbs
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 133]
  sha: 0f733313c6
  plan: pour(bacon); human
- span: [137, 181]
  sha: 55955c81d4
  plan: human
- span: [185, 230]
  sha: 7e44ded393
  plan: human
- span: [234, 284]
  sha: 5fef0fadf1
  plan: pour(onions); pour(mushrooms); mix; human
- span: [288, 305]
  sha: c698cc86bd
  plan: human
- span: [309, 360]
  sha: fbd7b736d8
  plan: pour(beef); pour(egg); pour(milk); mix
- span: [364, 396]
  sha: 51d550ba15
  plan: mix
- span: [400, 473]
  sha: ac09af45f6
  plan: pour(swiss_cheese); mix
- span: [478, 531]
  sha: 9458e273aa
  plan: pour(cornflake_crumbs); mix; mix
- span: [536, 583]
  sha: 4a8f9097d9
  plan: human; scrape
- span: [588, 624]
  sha: b81fbed14c
  plan: bake(1h)
- span: [629, 685]
  sha: 30dc685ba8
  plan: human
- span: [690, 755]
  sha: 9bbf83955b
  plan: bake(5m)
