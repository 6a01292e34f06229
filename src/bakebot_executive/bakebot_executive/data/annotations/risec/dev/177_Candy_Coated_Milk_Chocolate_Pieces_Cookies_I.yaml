risec: dev/177_Candy_Coated_Milk_Chocolate_Pieces_Cookies_I
title: Candy Coated Milk Chocolate Pieces Cookies I
ingredients:
- shortening
- sugars
- eggs
- vanilla
- candies
sentences:
- span: [3, 49]
  sha: 76eb6fe42a
  plan: preheat(375F)
- span: [53, 116]
  sha: d27557a66d
  plan: pour(shortening); pour(sugars); pour(eggs); pour(vanilla); mix
- span: [120, 193]
  sha: 10965facc6
  plan: mix
- span: [197, 233]
  sha: 2799e3a9ee
  plan: mix
- span: [237, 261]
  sha: c63c695b91
  plan: pour(candies); mix
- span: [265, 274]
  sha: b4540a6dea
  plan: mix
- span: [278, 350]
  sha: 67faa70ddc
  plan: scrape
- span: [354, 379]
  sha: 74b7009b3b
  plan: bake(10m)
