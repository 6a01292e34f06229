risec: train/115_Chocolate_Cream_Dessert
title: Chocolate Cream Dessert
ingredients:
- margarine
- flour
- cream cheese
- sweetener
- whipped topping
- milk
- pudding mix
sentences:
- span: [3, 53]
  sha: 1463f83446
  plan: pour(margarine); pour(flour); mix
- span: [57, 124]
  sha: 2d849f663c
  plan: scrape
- span: [128, 193]
  sha: d4a7159528
  plan: bake(15m, 350F)
- span: [197, 213]
  sha: 2cf47e7d40
  plan: cool
- span: [217, 280]
  sha: ac300cb866
  plan: pour(cream_cheese); pour(sweetener); mix
- span: [284, 320]
  sha: 33b1d2bbfe
  plan: pour(whipped_topping); mix
- span: [324, 356]
  sha: '3454933705'
  plan: scrape
- span: [360, 407]
  sha: f83f71372c
  plan: pour(milk); pour(pudding_mix); mix
- span: [411, 443]
  sha: '5135937794'
  plan: mix
- span: [448, 474]
  sha: dad57638ca
  plan: wait(2m)
- span: [479, 508]
  sha: 16a3b2ad8e
  plan: scrape
- span: [513, 552]
  sha: a725f439af
  plan: ''
  reason: repeat (whipped topping already added)
