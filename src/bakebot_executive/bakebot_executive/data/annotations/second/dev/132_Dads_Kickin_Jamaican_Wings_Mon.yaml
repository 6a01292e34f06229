risec: dev/132_Dads_Kickin_Jamaican_Wings_Mon
title: Dads Kickin Jamaican Wings Mon
ingredients:
- jerk seasoning
- oil
- garlic
- ginger
- green onions
- jalapeno
- wings
sentences:
- span: [3, 131]
  sha: 439e3c6bb3
  plan: pour(jerk_seasoning); pour(oil); pour(garlic); pour(ginger); pour(green_onions); pour(jalapeno); mix
- span: [135, 207]
  sha: 573a8b921f
  plan: human; pour(wings)
- span: [211, 275]
  sha: 8933086c71
  plan: human; refrigerate(8h)
- span: [279, 325]
  sha: f6b8193f98
  plan: preheat(300F)
- span: [329, 370]
  sha: e4a57d8cd3
  plan: bake(2h)
