risec: train/104_Bacon_Wrapped_Smokies
title: Bacon Wrapped Smokies
ingredients:
- bacon
- cocktail wiener
- brown sugar
sentences:
- span: [3, 53]
  sha: f805cfd4b2
  plan: preheat(325F)
- span: [57, 99]
  sha: 045d3e1c36
  plan: refrigerate
- span: [103, 179]
  sha: 700d1bead2
  plan: human
- span: [183, 213]
  sha: 9c20759114
  plan: pour(cocktail_wiener); pour(bacon)
- span: [217, 258]
  sha: 44aeb96154
  plan: sprinkle(brown_sugar)
- span: [262, 331]
  sha: 764f570fbd
  plan: bake(40m)
- span: [335, 405]
  sha: 2b9f4829e6
  plan: human
