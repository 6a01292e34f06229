risec: dev/155_Cawl_Traditional_Welsh_Broth
title: Cawl Traditional Welsh Broth
ingredients:
- water
- beef shank
- onions
- carrots
- rutabaga
- salt
- pepper
- potatoes
- leeks
- cabbage
- parsley
sentences:
- span: [3, 38]
  sha: 1ed0627d10
  plan: human
- span: [42, 86]
  sha: d6b870fa0b
  plan: pour(beef_shank); human
- span: [90, 109]
  sha: f626c9efc6
  plan: cool(8h)
- span: [113, 194]
  sha: 15ca096649
  plan: human
- span: [198, 261]
  sha: 0200cb1fe7
  plan: human
- span: [265, 307]
  sha: ba6359b85c
  plan: human
- span: [311, 344]
  sha: 3a8aba2f57
  plan: pour(onions); pour(carrots); pour(rutabaga)
- span: [348, 376]
  sha: 6eb24d41b7
  plan: sprinkle(salt); sprinkle(pepper)
- span: [380, 398]
  sha: f09bb8f41c
  plan: human
- span: [403, 459]
  sha: 9d53dd4829
  plan: pour(potatoes); human
- span: [464, 518]
  sha: d5e9991278
  plan: pour(leeks); pour(cabbage); pour(parsley); mix
- span: [523, 569]
  sha: 6f4005996a
  plan: human
