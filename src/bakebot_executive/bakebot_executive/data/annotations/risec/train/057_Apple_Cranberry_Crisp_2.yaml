risec: train/057_Apple_Cranberry_Crisp_2
title: Apple Cranberry Crisp 2
ingredients:
- apples
- cranberries
- white sugar
- cinnamon
- nutmeg
- oats
- flour
- brown sugar
- butter
- pecans
sentences:
- span: [3, 86]
  sha: bff31aabb2
  plan: preheat(375F); grease
- span: [90, 174]
  sha: ce57d4cbf1
  plan: pour(apples); pour(cranberries); pour(white_sugar); pour(cinnamon); pour(nutmeg); mix
- span: [178, 208]
  sha: '7867660919'
  plan: scrape
- span: [212, 266]
  sha: a3c1844a25
  plan: pour(oats); pour(flour); pour(brown_sugar); mix
- span: [270, 311]
  sha: fd9500d0ea
  plan: pour(butter); mix
- span: [315, 352]
  sha: 7bf6f0dea9
  plan: pour(pecans); mix; scrape
- span: [356, 457]
  sha: c20f556d71
  plan: bake(40m)
