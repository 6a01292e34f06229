risec: train/070_Alisons_Slow_Cooker_Vegetable_Beef_Soup
title: Alisons Slow Cooker Vegetable Beef Soup
ingredients:
- beef
- water
- onion
- tomatoes
- mixed vegetables
- potatoes
- bouillon
- pepper
- salt
- basil
sentences:
- span: [3, 31]
  sha: db369f4bf9
  plan: pour(beef)
- span: [35, 49]
  sha: e7372b3b89
  plan: pour(water)
- span: [53, 108]
  sha: 38339c62ad
  plan: pour(onion); pour(tomatoes); pour(mixed_vegetables); pour(potatoes); mix
- span: [112, 157]
  sha: f2aaa3d9d1
  plan: sprinkle(bouillon); sprinkle(pepper); sprinkle(salt); sprinkle(basil)
- span: [161, 181]
  sha: 703e0fac0e
  plan: human
