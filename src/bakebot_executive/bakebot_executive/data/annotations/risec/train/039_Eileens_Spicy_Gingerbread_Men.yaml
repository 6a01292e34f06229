risec: train/039_Eileens_Spicy_Gingerbread_Men
title: Eileens Spicy Gingerbread Men
ingredients:
- margarine
- sugar
- molasses
- egg yolk
- flour
- salt
- baking powder
- baking soda
- cinnamon
- cloves
- ginger
- nutmeg
sentences:
- span: [3, 72]
  sha: 18de82ae7a
  plan: pour(margarine); pour(sugar); mix
- span: [76, 106]
  sha: 0f56c370e8
  plan: pour(molasses); pour(egg_yolk); mix
- span: [110, 246]
  sha: 77efbe5c5f
  plan: pour(flour); pour(salt); pour(baking_powder); pour(baking_soda); pour(cinnamon); pour(cloves); pour(ginger);
    pour(nutmeg); mix; mix
- span: [250, 289]
  sha: 1dd399e71f
  plan: human; refrigerate(1h)
- span: [293, 343]
  sha: d0ab4fbf94
  plan: preheat(350F)
- span: [347, 418]
  sha: b8963dffc4
  plan: human
- span: [422, 466]
  sha: 47f9a8ba97
  plan: human
- span: [470, 526]
  sha: 279d1611ba
  plan: scrape
- span: [530, 589]
  sha: 5bb57c3854
  plan: bake(8m)
- span: [594, 642]
  sha: 395ef4d7b9
  plan: human; cool
- span: [647, 675]
  sha: bf4c830bc4
  plan: human
