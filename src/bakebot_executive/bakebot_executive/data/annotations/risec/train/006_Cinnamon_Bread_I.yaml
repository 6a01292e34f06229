risec: train/006_Cinnamon_Bread_I
title: Cinnamon Bread I
ingredients:
- flour
- sugar
- baking powder
- baking soda
- cinnamon
- salt
- buttermilk
- oil
- eggs
- vanilla
- butter
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 82]
  sha: 87ef907efa
  plan: grease
- span: [86, 231]
  sha: dcb3db3b5c
  plan: pour(flour); pour(sugar); pour(baking_powder); pour(baking_soda); pour(cinnamon); pour(salt); pour(buttermilk);
    pour(oil); pour(eggs); pour(vanilla)
- span: [235, 250]
  sha: 87de3da384
  plan: mix
- span: [254, 282]
  sha: 161b644bc3
  plan: scrape
- span: [286, 297]
  sha: 76cc16477f
  plan: human
- span: [301, 389]
  sha: bed0b6b23a
  plan: pour(butter); mix; mix
- span: [393, 431]
  sha: 5a347e04bd
  plan: scrape
- span: [435, 504]
  sha: 03ef645282
  plan: human
- span: [509, 535]
  sha: d822f8c5a2
  plan: bake(50m)
- span: [540, 560]
  sha: 8f399ce729
  plan: human
- span: [565, 604]
  sha: 0bf170c2ba
  plan: ''
  reason: description
- span: [609, 647]
  sha: 849ce12268
  plan: human; cool
