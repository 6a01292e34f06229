risec: train/060_Churros
title: Churros
ingredients:
- water
- sugar
- salt
- vegetable oil
- flour
- cinnamon
sentences:
- span: [3, 118]
  sha: cf539c1ed2
  plan: pour(water); pour(sugar); pour(salt); pour(vegetable_oil); mix
- span: [122, 159]
  sha: b78554b025
  plan: human
- span: [163, 204]
  sha: 58f69a2b71
  plan: pour(flour); mix
- span: [208, 291]
  sha: 36ca5f1789
  plan: human
- span: [295, 348]
  sha: c740056287
  plan: human
- span: [352, 392]
  sha: 7784d483f6
  plan: human
- span: [396, 431]
  sha: 201a1b2659
  plan: pour(cinnamon); mix
- span: [435, 486]
  sha: 9ca0c5d29c
  plan: human
