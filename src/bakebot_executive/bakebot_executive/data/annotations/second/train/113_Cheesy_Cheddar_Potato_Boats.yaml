risec: train/113_Cheesy_Cheddar_Potato_Boats
title: Cheesy Cheddar Potato Boats
ingredients:
- potato
- ranch
- cheese
- green onions
- bacon bits
sentences:
- span: [3, 33]
  sha: 053bd7e84f
  plan: preheat(375F)
- span: [37, 100]
  sha: 71388fb4bd
  plan: human
- span: [104, 126]
  sha: 8feb0c73fb
  plan: human
- span: [130, 151]
  sha: 76a0509dcf
  plan: sprinkle(cheese)
- span: [155, 201]
  sha: 25d0df96f4
  plan: bake(10m)
- span: [205, 261]
  sha: afcffac3c9
  plan: sprinkle(green_onions); sprinkle(bacon_bits)
