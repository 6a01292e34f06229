risec: train/078_Chicken_Fried_Chops_2
title: Chicken Fried Chops 2
ingredients:
- flour
- salt
- mustard
- garlic powder
- pork chops
- oil
- soup
- water
sentences:
- span: [3, 88]
  sha: 45df6fab68
  plan: pour(flour); pour(salt); pour(mustard); pour(garlic_powder); mix; human
- span: [92, 143]
  sha: 855c80ad6b
  plan: human
- span: [147, 170]
  sha: d1e0800e58
  plan: pour(pork_chops)
- span: [174, 214]
  sha: 7e6c623429
  plan: pour(soup); pour(water); mix
- span: [218, 278]
  sha: de4466f149
  plan: human
- span: [282, 343]
  sha: 6fa03fac65
  plan: human
