risec: dev/162_Cindis_Egg_Rolls
title: Cindis Egg Rolls
ingredients:
- pork
- cabbage
- carrot
- green bell pepper
- onion
- garlic
- ginger
- cornstarch
- soy sauce
- molasses
- oil
- egg roll wrapper
sentences:
- span: [3, 50]
  sha: ed74116e26
  plan: human
- span: [54, 74]
  sha: 615032199d
  plan: drain(pork)
- span: [78, 164]
  sha: 14c9a085d5
  plan: pour(cabbage); pour(carrot); pour(green_bell_pepper); pour(onion); pour(garlic); pour(ginger); mix
- span: [168, 242]
  sha: cf05f2f555
  plan: pour(cornstarch); pour(soy_sauce); pour(molasses); mix
- span: [246, 276]
  sha: e22de8ff09
  plan: human
- span: [280, 369]
  sha: d652abcd61
  plan: mix; human
- span: [373, 416]
  sha: '6780773022'
  plan: human; pour(pork); mix
- span: [420, 451]
  sha: 5d798a859b
  plan: mix
- span: [455, 521]
  sha: 79e524f5cc
  plan: human
- span: [526, 584]
  sha: 9579155b26
  plan: human
- span: [589, 629]
  sha: 28d428099e
  plan: human
- span: [634, 666]
  sha: fba11d6273
  plan: human
- span: [671, 703]
  sha: fe57bf9e1d
  plan: human
- span: [708, 767]
  sha: a1b6de6b52
  plan: human
- span: [772, 830]
  sha: 1c295f9681
  plan: human
