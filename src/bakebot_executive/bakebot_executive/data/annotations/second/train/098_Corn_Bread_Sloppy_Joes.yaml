risec: train/098_Corn_Bread_Sloppy_Joes
title: Corn Bread Sloppy Joes
ingredients:
- corn bread
- egg
- milk
- beef
- onion
- spaghetti sauce
- corn
- chilies
- sloppy joe mix
- cheese
sentences:
- span: [3, 87]
  sha: a2cd83583a
  plan: human
- span: [91, 195]
  sha: 20870165ca
  plan: human; drain(beef); drain(onion)
- span: [199, 261]
  sha: 331055c0e1
  plan: pour(spaghetti_sauce); pour(corn); pour(chilies); pour(sloppy_joe_mix); mix
- span: [265, 281]
  sha: c0bc04f87e
  plan: human
- span: [285, 332]
  sha: 53c526dd2b
  plan: human
- span: [336, 412]
  sha: d0ef549eec
  plan: sprinkle(cheese); human
- span: [416, 471]
  sha: 845a45c865
  plan: human
- span: [475, 503]
  sha: 4aff5e6d4d
  plan: human
