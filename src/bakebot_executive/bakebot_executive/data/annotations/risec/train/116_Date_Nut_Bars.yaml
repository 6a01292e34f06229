risec: train/116_Date_Nut_Bars
title: Date Nut Bars
ingredients:
- sugar
- flour
- baking powder
- salt
- dates
- nuts
- eggs
- butter
- vanilla
- confectioners sugar
sentences:
- span: [3, 82]
  sha: abd28240b0
  plan: pour(sugar); pour(flour); pour(baking_powder); pour(salt); pour(dates); pour(nuts); mix
- span: [86, 194]
  sha: d8383fcc8b
  plan: pour(eggs); pour(butter); pour(vanilla); mix
- span: [198, 228]
  sha: 70ab85a586
  plan: scrape
- span: [232, 294]
  sha: d545c5a836
  plan: bake(20m, 350F)
- span: [298, 323]
  sha: 2f2c453453
  plan: cool
- span: [327, 358]
  sha: e58400ef4f
  plan: sprinkle(confectioners_sugar)
