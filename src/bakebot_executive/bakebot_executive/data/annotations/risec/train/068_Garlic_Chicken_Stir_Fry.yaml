risec: train/068_Garlic_Chicken_Stir_Fry
title: Garlic Chicken Stir Fry
ingredients:
- peanut oil
- garlic
- ginger root
- green onions
- salt
- chicken
- sweet onions
- cabbage
- bell pepper
- peas
- broth
- soy sauce
- sugar
- cornstarch
sentences:
- span: [3, 45]
  sha: 953d421fd7
  plan: human
- span: [49, 150]
  sha: 8bba7927f6
  plan: pour(garlic); pour(ginger_root); pour(green_onions); pour(salt); mix
- span: [154, 212]
  sha: 91b81e8254
  plan: human
- span: [216, 267]
  sha: 692dcb7c67
  plan: pour(chicken); mix
- span: [271, 357]
  sha: e0aaa7af1f
  plan: pour(sweet_onions); pour(cabbage); pour(bell_pepper); pour(peas); pour(broth); human
- span: [361, 449]
  sha: b16f26c482
  plan: pour(soy_sauce); pour(sugar); pour(cornstarch); mix
- span: [453, 560]
  sha: d76f750df5
  plan: mix
- span: [564, 608]
  sha: 16cb17eff6
  plan: human
