risec: train/046_Cranberry_Apple_Pie_II
title: Cranberry Apple Pie II
ingredients:
- pastry
- apples
- cranberry sauce
- brown sugar
- flour
- cinnamon
- nutmeg
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 82]
  sha: e201b08469
  plan: human
- span: [86, 119]
  sha: 60e21133ac
  plan: peel(apples); core(apples); slice(apples)
- span: [123, 188]
  sha: c5632db685
  plan: pour(apples); pour(cranberry_sauce); mix
- span: [192, 267]
  sha: e894eaba42
  plan: pour(brown_sugar); pour(flour); pour(cinnamon); pour(nutmeg); mix
- span: [271, 286]
  sha: 6325d246c4
  plan: mix
- span: [290, 329]
  sha: f4aca67395
  plan: scrape
- span: [333, 354]
  sha: b1e8587809
  plan: human
- span: [358, 370]
  sha: 499df8e67c
  plan: human
- span: [375, 398]
  sha: ea705b98b4
  plan: human
- span: [403, 478]
  sha: 44635c0c7c
  plan: bake(1h)
