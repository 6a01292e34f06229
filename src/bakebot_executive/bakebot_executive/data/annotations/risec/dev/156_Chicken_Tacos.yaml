risec: dev/156_Chicken_Tacos
title: Chicken Tacos
ingredients:
- chicken
- lemonade
- olive oil
- lime juice
- worcestershire sauce
- garlic powder
- onion powder
- bay leaf
- tortillas
- lettuce
- tomatoes
- cheese
- salsa
- sour cream
sentences:
- span: [3, 115]
  sha: 5409dccdf3
  plan: pour(chicken); pour(lemonade); pour(olive_oil); pour(lime_juice); pour(worcestershire_sauce); mix
- span: [119, 173]
  sha: d6e83b60c6
  plan: sprinkle(garlic_powder); sprinkle(onion_powder); sprinkle(bay_leaf)
- span: [177, 256]
  sha: a976936226
  plan: human
- span: [260, 326]
  sha: dd4b56657c
  plan: human
- span: [330, 385]
  sha: d4e834ab60
  plan: human
- span: [389, 462]
  sha: eb0b0afa2b
  plan: human
- span: [466, 539]
  sha: baf354b7d4
  plan: ''
  reason: note
