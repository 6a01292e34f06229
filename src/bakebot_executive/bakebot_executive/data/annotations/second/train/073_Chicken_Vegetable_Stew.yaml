risec: train/073_Chicken_Vegetable_Stew
title: Chicken Vegetable Stew
ingredients:
- onion
- chicken breast
- carrots
- potatoes
- salt
- turmeric
- tomato paste
- water
- garlic powder
- black pepper
sentences:
- span: [3, 84]
  sha: 890caf7dc1
  plan: pour(onion); pour(chicken_breast); pour(carrots); pour(potatoes)
- span: [88, 114]
  sha: dde79e5763
  plan: pour(salt); pour(turmeric)
- span: [118, 161]
  sha: 76da90ff5a
  plan: pour(tomato_paste); pour(water); mix
- span: [165, 229]
  sha: f1ee2b2ad4
  plan: pour(garlic_powder); pour(black_pepper)
- span: [233, 278]
  sha: acfcc95418
  plan: human
- span: [282, 288]
  sha: 9d7bdafcc1
  plan: human
