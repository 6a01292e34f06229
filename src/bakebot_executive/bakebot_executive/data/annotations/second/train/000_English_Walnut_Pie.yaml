risec: train/000_English_Walnut_Pie
title: English Walnut Pie
ingredients:
- eggs
- sugar
- salt
- vanilla
- syrup
- butter
- nuts
- pie shell
sentences:
- span: [3, 49]
  sha: a8f7e9f6d9
  plan: preheat(400F)
- span: [53, 83]
  sha: 77fe167a2c
  plan: pour(eggs); mix
- span: [87, 126]
  sha: ce611d8764
  plan: pour(sugar); pour(salt); pour(vanilla); pour(syrup); mix
- span: [130, 190]
  sha: 0a0b116e52
  plan: human; pour(butter)
- span: [194, 211]
  sha: 9ad5df64e6
  plan: pour(nuts); mix
- span: [215, 243]
  sha: '2180032088'
  plan: scrape
- span: [247, 285]
  sha: 76a3a95277
  plan: bake(10m)
- span: [289, 376]
  sha: c7f364a794
  plan: preheat(300F); bake(35m)
