risec: train/125_Caribbean_Canadian_Glazed_Chicken
title: Caribbean Canadian Glazed Chicken
ingredients:
- ketchup
- pineapple juice
- molasses
- rum
- mustard
- garlic
- salt
- pepper
- chicken
sentences:
- span: [3, 107]
  sha: 2cd112d035
  plan: pour(ketchup); pour(pineapple_juice); pour(molasses); pour(rum); pour(mustard); pour(garlic); mix
- span: [111, 161]
  sha: 1fea780a82
  plan: sprinkle(salt); sprinkle(pepper); mix
- span: [165, 295]
  sha: b375d10c23
  plan: pour(chicken); human
- span: [299, 372]
  sha: 26def6b4e3
  plan: human; refrigerate(2h)
- span: [376, 410]
  sha: eab837f582
  plan: refrigerate()
- span: [414, 461]
  sha: 4be3d60d17
  plan: preheat(375F)
- span: [465, 596]
  sha: 586d3fa954
  plan: human; bake(25m)
- span: [600, 699]
  sha: 49d829ceed
  plan: human; bake(25m)
- span: [703, 725]
  sha: 72f3cb85d1
  plan: human
- span: [730, 820]
  sha: 35c22973f2
  plan: human
