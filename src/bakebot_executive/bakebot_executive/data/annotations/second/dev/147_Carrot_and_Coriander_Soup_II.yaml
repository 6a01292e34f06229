risec: dev/147_Carrot_and_Coriander_Soup_II
title: Carrot and Coriander Soup II
ingredients:
- carrots
- onion
- vegetable broth
- cilantro
sentences:
- span: [3, 80]
  sha: 13e42a419f
  plan: pour(carrots); pour(onion); pour(vegetable_broth); pour(cilantro)
- span: [84, 157]
  sha: 419a160de7
  plan: human
- span: [161, 205]
  sha: f1f6fee05c
  plan: human; cool
- span: [209, 272]
  sha: 488d47344a
  plan: mix
- span: [276, 311]
  sha: 8142bbc5b4
  plan: human
