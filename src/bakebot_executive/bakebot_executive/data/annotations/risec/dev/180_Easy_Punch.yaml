risec: dev/180_Easy_Punch
title: Easy Punch
ingredients:
- drink mix
- pineapple juice
- sugar
- water
- ginger ale
sentences:
- span: [3, 77]
  sha: 3f2e9bf939
  plan: pour(drink_mix); pour(pineapple_juice); pour(sugar); pour(water); mix
- span: [81, 102]
  sha: 3159cf72b4
  plan: mix
- span: [106, 129]
  sha: acc9f63960
  plan: pour(ginger_ale); mix
