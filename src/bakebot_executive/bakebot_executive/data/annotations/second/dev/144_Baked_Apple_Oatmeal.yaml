risec: dev/144_Baked_Apple_Oatmeal
title: Baked Apple Oatmeal
ingredients:
- milk
- brown sugar
- butter
- salt
- cinnamon
sentences:
- span: [3, 68]
  sha: 34b7d03244
  plan: human
- span: [72, 110]
  sha: b8e3c85f78
  plan: pour(milk); pour(brown_sugar); pour(butter); pour(salt); pour(cinnamon); mix
- span: [114, 151]
  sha: e97d5ac1aa
  plan: scrape
- span: [155, 202]
  sha: 3a0bd466e6
  plan: human; bake(45m, 350F)
