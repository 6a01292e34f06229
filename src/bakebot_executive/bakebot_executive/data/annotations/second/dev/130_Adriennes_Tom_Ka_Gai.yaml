risec: dev/130_Adriennes_Tom_Ka_Gai
title: Adriennes Tom Ka Gai
ingredients:
- peanut oil
- garlic
- ginger
- lemon grass
- red pepper
- coriander
- cumin
- chicken
- onion
- bok choy
- water
- coconut milk
- fish sauce
- cilantro
sentences:
- span: [3, 57]
  sha: 151a6cf3f9
  plan: human
- span: [61, 165]
  sha: 9393264ce0
  plan: pour(garlic); pour(ginger); pour(lemon_grass); pour(red_pepper); pour(coriander); pour(cumin); mix; human
- span: [169, 274]
  sha: e943be287d
  plan: pour(chicken); pour(onion); mix; human; mix
- span: [278, 345]
  sha: 1a6be232b3
  plan: pour(bok_choy); mix; human
- span: [349, 402]
  sha: 108f8841e3
  plan: pour(water); pour(coconut_milk); pour(fish_sauce); pour(cilantro); mix
- span: [406, 489]
  sha: 815bc13e8c
  plan: human
