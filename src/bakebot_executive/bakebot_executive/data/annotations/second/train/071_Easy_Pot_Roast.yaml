risec: train/071_Easy_Pot_Roast
title: Easy Pot Roast
ingredients:
- roast
- water
- soup mix
- worcestershire sauce
- vegetables
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 120]
  sha: 782ddf7264
  plan: human; pour(roast)
- span: [124, 191]
  sha: 295b552d41
  plan: pour(water); pour(soup_mix); pour(worcestershire_sauce); mix; scrape
- span: [195, 226]
  sha: 43312b6c19
  plan: pour(vegetables)
- span: [230, 263]
  sha: 727f734467
  plan: human
- span: [267, 349]
  sha: 525756f35b
  plan: preheat(300F)
- span: [353, 432]
  sha: 31448ce3ba
  plan: bake(90m)
