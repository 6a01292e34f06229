risec: train/012_Fried_Beef_Ribs
title: Fried Beef Ribs
ingredients:
- salt
- black pepper
- cayenne pepper
- garlic salt
- onion salt
- flour
- egg
- ribs
sentences:
- span: [3, 65]
  sha: b8c9cfec2f
  plan: human
- span: [69, 168]
  sha: 4d2cb00268
  plan: pour(salt); pour(black_pepper); pour(cayenne_pepper); pour(garlic_salt); pour(onion_salt); mix
- span: [172, 216]
  sha: d87f5a9e14
  plan: pour(flour)
- span: [220, 247]
  sha: 50dc2a2866
  plan: pour(egg); mix
- span: [251, 294]
  sha: 0e1118c18c
  plan: human
- span: [298, 361]
  sha: f867e4f339
  plan: human
- span: [365, 480]
  sha: 1315524d29
  plan: human
- span: [484, 509]
  sha: 100d463809
  plan: human
