risec: train/072_Classic_Peanut_Butter_Cookies
title: Classic Peanut Butter Cookies
ingredients:
- butter
- peanut butter
- sugar
- eggs
- flour
- baking powder
- baking soda
- salt
sentences:
- span: [3, 51]
  sha: f8acdb10ad
  plan: pour(butter); pour(peanut_butter); pour(sugar); mix
- span: [55, 68]
  sha: 53a7b7b63f
  plan: pour(eggs); mix
- span: [72, 150]
  sha: 88d8891ab6
  plan: pour(flour); pour(baking_powder); pour(baking_soda); pour(salt); mix
- span: [154, 171]
  sha: cafaacb86e
  plan: mix
- span: [175, 213]
  sha: 83ee91fe0b
  plan: refrigerate(1h)
- span: [217, 265]
  sha: c397da8f6b
  plan: human; scrape
- span: [269, 329]
  sha: 1506da5100
  plan: human
- span: [333, 425]
  sha: 364548d78c
  plan: bake(10m, 375F)
- span: [429, 446]
  sha: fd3d84b883
  plan: ''
  reason: warning
