risec: train/048_Black_Bean_Chili
title: Black Bean Chili
ingredients:
- oil
- onion
- red bell peppers
- jalapeno
- mushrooms
- tomatoes
- corn
- black pepper
- cumin
- chili powder
- black beans
- chicken broth
- salt
sentences:
- span: [3, 54]
  sha: fbd52ea04a
  plan: human
- span: [58, 184]
  sha: 9812359cd9
  plan: human
- span: [188, 237]
  sha: c324c80d20
  plan: sprinkle(black_pepper); sprinkle(cumin); sprinkle(chili_powder)
- span: [241, 289]
  sha: e0f37cb2c7
  plan: pour(black_beans); pour(chicken_broth); pour(salt); mix
- span: [293, 309]
  sha: f8578e0dac
  plan: human
- span: [313, 424]
  sha: 4a914fca85
  plan: human; mix; mix
- span: [428, 461]
  sha: 8e376f22a8
  plan: human
