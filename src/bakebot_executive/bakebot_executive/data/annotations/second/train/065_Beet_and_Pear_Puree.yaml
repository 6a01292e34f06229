risec: train/065_Beet_and_Pear_Puree
title: Beet and Pear Puree
ingredients:
- beets
- butter
- onion
- pears
- sugar
- vinegar
- salt
sentences:
- span: [3, 49]
  sha: 7fed6355d5
  plan: preheat(400F)
- span: [53, 93]
  sha: e0de724c74
  plan: human; pour(beets)
- span: [97, 163]
  sha: 448c92cf6b
  plan: bake(45m); cool
- span: [167, 215]
  sha: 0936134f0a
  plan: human
- span: [219, 303]
  sha: 020c1ee664
  plan: pour(onion); pour(pears); pour(sugar); pour(vinegar); mix; human; mix
- span: [307, 372]
  sha: bdfca6aff5
  plan: human
- span: [376, 433]
  sha: 2f1cf5b3fd
  plan: mix
- span: [437, 487]
  sha: e01158f52d
  plan: pour(salt); mix
- span: [491, 535]
  sha: d39de797a8
  plan: mix
