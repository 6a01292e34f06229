risec: train/122_Diegos_Special_Beef_Stew
title: Diegos Special Beef Stew
ingredients:
- beef
- flour
- oil
- butter
- onion
- wine
- beef bouillon
- water
- potato
- carrots
- rosemary
- thyme
- garlic powder
- pepper
- worcestershire sauce
sentences:
- span: [3, 58]
  sha: 6f3d0919d9
  plan: pour(beef); pour(flour)
- span: [62, 108]
  sha: 4924a84afd
  plan: human; mix
- span: [112, 184]
  sha: af73692b7e
  plan: human
- span: [188, 214]
  sha: bb703b0e1c
  plan: human
- span: [218, 295]
  sha: c51a9904b5
  plan: human
- span: [299, 341]
  sha: 661928e83f
  plan: human
- span: [345, 416]
  sha: 75d6542ffb
  plan: pour(wine)
- span: [420, 498]
  sha: 54496c6dbe
  plan: human; pour(beef_bouillon); pour(water)
- span: [502, 602]
  sha: 2806aff17b
  plan: pour(potato); pour(carrots); sprinkle(rosemary); sprinkle(thyme); sprinkle(garlic_powder); sprinkle(pepper)
- span: [607, 655]
  sha: 29c224f18b
  plan: pour(worcestershire_sauce); mix
- span: [660, 710]
  sha: 0b199ad46a
  plan: ''
  reason: already added
- span: [715, 773]
  sha: 230aef2701
  plan: human
