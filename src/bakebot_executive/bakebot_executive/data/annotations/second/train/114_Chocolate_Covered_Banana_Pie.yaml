risec: train/114_Chocolate_Covered_Banana_Pie
title: Chocolate Covered Banana Pie
ingredients:
- cookie crumbs
- pecans
- butter
- chocolate chips
- milk
- marshmallows
- bananas
- pudding mix
- whipped topping
- chocolate bar
sentences:
- span: [3, 66]
  sha: fbdb8b152d
  plan: pour(cookie_crumbs); pour(pecans); pour(butter); mix
- span: [70, 99]
  sha: ced8c4b552
  plan: scrape
- span: [103, 155]
  sha: 69ae0bd5e2
  plan: bake(5m, 375F)
- span: [159, 164]
  sha: 590e9784ea
  plan: cool
- span: [168, 244]
  sha: 60cd60f1cf
  plan: pour(chocolate_chips); pour(milk); pour(marshmallows); mix
- span: [248, 280]
  sha: ec10b86987
  plan: mix
- span: [284, 307]
  sha: a91c7438e7
  plan: scrape
- span: [311, 328]
  sha: 63f1c220f9
  plan: refrigerate(1h)
- span: [332, 383]
  sha: ea3c1acd52
  plan: pour(bananas)
- span: [388, 458]
  sha: 74685b81ef
  plan: human
- span: [463, 523]
  sha: dc90ebc95c
  plan: pour(whipped_topping); mix
- span: [528, 562]
  sha: e6aba46eba
  plan: scrape
- span: [567, 600]
  sha: 16cd3a114a
  plan: human
- span: [605, 643]
  sha: 92d140d69a
  plan: refrigerate(2h)
