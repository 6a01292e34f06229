risec: train/052_Cinnamon_Sugar_Cookies_2
title: Cinnamon Sugar Cookies 2
ingredients:
- butter
- sugar
- oil
- eggs
- vanilla
- flour
- salt
- baking soda
- cinnamon
- cream of tartar
- pecans
- colored sugar
sentences:
- span: [3, 60]
  sha: 4a55d1f595
  plan: pour(butter); pour(sugar); pour(oil); mix
- span: [64, 95]
  sha: d0c1f4c125
  plan: pour(eggs); pour(vanilla); mix
- span: [99, 158]
  sha: e278c7a53d
  plan: pour(flour); pour(salt); pour(baking_soda); pour(cinnamon); pour(cream_of_tartar)
- span: [162, 192]
  sha: d31ee6182d
  plan: pour(pecans); mix
- span: [196, 211]
  sha: fb7a8da8f3
  plan: human
- span: [215, 298]
  sha: d1914a5f14
  plan: scrape; human
- span: [302, 341]
  sha: 71da75693e
  plan: sprinkle(colored_sugar)
- span: [345, 385]
  sha: 9ad7c8cae4
  plan: bake(10m, 375F)
