risec: train/099_Fresh_Cranberry_Spiced_Tea
title: Fresh Cranberry Spiced Tea
ingredients:
- cranberries
- water
- orange juice
- pineapple juice
- lemon juice
- sugar
- cinnamon stick
- cloves
- allspice berries
sentences:
- span: [3, 52]
  sha: a0f5d5e799
  plan: pour(cranberries); pour(water)
- span: [56, 125]
  sha: a610aee8d2
  plan: human
- span: [129, 210]
  sha: 7ea3956f60
  plan: human; cool
- span: [214, 323]
  sha: cb0aee463f
  plan: human; pour(orange_juice); pour(pineapple_juice); pour(lemon_juice); pour(sugar); mix
- span: [327, 385]
  sha: 05f54cba1c
  plan: pour(cinnamon_stick); pour(cloves); pour(allspice_berries)
- span: [389, 409]
  sha: c429074a99
  plan: human
