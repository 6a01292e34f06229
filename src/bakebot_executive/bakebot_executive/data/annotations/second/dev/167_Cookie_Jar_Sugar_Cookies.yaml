risec: dev/167_Cookie_Jar_Sugar_Cookies
title: Cookie Jar Sugar Cookies
ingredients:
- flour
- baking powder
- baking soda
- salt
- nutmeg
- white sugar
- egg
- butter
- sour cream
- vanilla
sentences:
- span: [3, 74]
  sha: a3fda13970
  plan: pour(flour); pour(baking_powder); pour(baking_soda); pour(salt); pour(nutmeg); mix
- span: [78, 183]
  sha: 61d443b4ca
  plan: pour(white_sugar)
- span: [187, 218]
  sha: 6d22f5f9b0
  plan: human
- span: [222, 360]
  sha: 9e5a496a9c
  plan: human; pour(egg); pour(butter); mix
- span: [364, 461]
  sha: 6bdd8bb777
  plan: pour(sour_cream); pour(vanilla)
- span: [465, 484]
  sha: 2f68ddab03
  plan: mix
- span: [488, 523]
  sha: 29921856e0
  plan: human
- span: [527, 573]
  sha: 76eb6fe42a
  plan: preheat(375F)
- span: [577, 647]
  sha: 94980bfde6
  plan: human
- span: [652, 682]
  sha: 34429ab0aa
  plan: human
- span: [687, 785]
  sha: b2270ee3ae
  plan: scrape; bake(10m, 375F)
