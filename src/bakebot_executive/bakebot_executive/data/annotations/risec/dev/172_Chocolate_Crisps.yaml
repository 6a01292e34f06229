risec: dev/172_Chocolate_Crisps
title: Chocolate Crisps
ingredients:
- butter
- egg white
- sugar
- vanilla
- flour
- cocoa
- salt
- chocolate
- confectioners sugar
sentences:
- span: [3, 52]
  sha: af0daec512
  plan: preheat(300F)
- span: [56, 77]
  sha: ca9db52a82
  plan: grease
- span: [81, 152]
  sha: 4329c8589d
  plan: human
- span: [156, 184]
  sha: ca58410d01
  plan: pour(butter)
- span: [188, 229]
  sha: 8f34efed7c
  plan: pour(egg_white); pour(sugar); pour(vanilla); mix
- span: [233, 296]
  sha: 1709caeb95
  plan: pour(flour); pour(cocoa); pour(salt); mix; mix
- span: [300, 318]
  sha: 168e218bab
  plan: pour(chocolate); mix
- span: [322, 383]
  sha: 85a0e9feed
  plan: scrape
- span: [387, 413]
  sha: c48a423d3c
  plan: bake(12m)
- span: [418, 478]
  sha: 9ba74a7776
  plan: human; cool; sprinkle(confectioners_sugar)
