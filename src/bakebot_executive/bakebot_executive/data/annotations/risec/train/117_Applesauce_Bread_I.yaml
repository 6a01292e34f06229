risec: train/117_Applesauce_Bread_I
title: Applesauce Bread I
ingredients:
- eggs
- sugar
- oil
- applesauce
- sour cream
- flour
- baking powder
- soda
- cinnamon
- raisins
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 95]
  sha: 9a203fbdeb
  plan: grease; human
- span: [99, 134]
  sha: 7da4f4e6c5
  plan: pour(eggs); pour(sugar); pour(oil); mix
- span: [138, 193]
  sha: 6e20593c6d
  plan: pour(applesauce); pour(sour_cream); mix
- span: [197, 245]
  sha: 9f77a6e272
  plan: pour(flour); pour(baking_powder); pour(soda); pour(cinnamon); mix
- span: [249, 265]
  sha: 064ee7df2f
  plan: pour(raisins); mix
- span: [269, 300]
  sha: 192c6f35b7
  plan: scrape
- span: [304, 324]
  sha: 76e5cbcc1d
  plan: bake(80m)
- span: [328, 347]
  sha: 73fa566226
  plan: cool
