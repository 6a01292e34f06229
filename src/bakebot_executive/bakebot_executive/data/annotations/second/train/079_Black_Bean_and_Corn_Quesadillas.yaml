risec: train/079_Black_Bean_and_Corn_Quesadillas
title: Black Bean and Corn Quesadillas
ingredients:
- oil
- onion
- beans
- corn
- sugar
- salsa
- pepper flakes
- butter
- tortilla
- cheese
sentences:
- span: [3, 49]
  sha: ca5dfd60a2
  plan: human
- span: [53, 109]
  sha: 9c0e532f9a
  plan: pour(onion); mix; human
- span: [113, 188]
  sha: b9465926bc
  plan: pour(beans); pour(corn); mix; pour(sugar); pour(salsa); pour(pepper_flakes); mix
- span: [192, 235]
  sha: 354b6866a1
  plan: human
- span: [239, 306]
  sha: b68c78db73
  plan: human
- span: [310, 411]
  sha: a9b70ca60b
  plan: pour(tortilla); sprinkle(cheese)
- span: [415, 502]
  sha: 75ff2cadd1
  plan: human
- span: [506, 550]
  sha: 96e4d8d472
  plan: human
