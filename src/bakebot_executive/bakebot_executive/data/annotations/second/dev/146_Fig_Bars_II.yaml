risec: dev/146_Fig_Bars_II
title: Fig Bars II
ingredients:
- eggs
- sugar
- flour
- baking powder
- salt
- cloves
- cinnamon
- allspice
- vanilla
- figs
- walnuts
- confectioners sugar
sentences:
- span: [3, 53]
  sha: f805cfd4b2
  plan: preheat(325F)
- span: [57, 97]
  sha: fc3d31fc97
  plan: grease; human
- span: [101, 159]
  sha: 7f2d2e78e6
  plan: pour(eggs); pour(sugar); mix
- span: [163, 290]
  sha: 9715fd082e
  plan: pour(flour); pour(baking_powder); pour(salt); pour(cloves); pour(cinnamon); pour(allspice); mix; pour(vanilla);
    mix
- span: [294, 339]
  sha: 8a10928c1d
  plan: pour(figs); pour(walnuts); mix
- span: [343, 399]
  sha: 0477188793
  plan: scrape
- span: [403, 474]
  sha: 9ccb3ab169
  plan: bake(20m)
- span: [478, 551]
  sha: 30633aa262
  plan: human
