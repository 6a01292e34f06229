risec: dev/126_Apple_Pie_2
title: Apple Pie 2
ingredients:
- apple juice
- apple cider
- sugar
- cinnamon sticks
- grain alcohol
sentences:
- span: [3, 79]
  sha: ee3c26c906
  plan: pour(apple_juice); pour(apple_cider); pour(sugar); pour(cinnamon_sticks); mix
- span: [83, 146]
  sha: 4a6f96b4be
  plan: human; cool
- span: [150, 204]
  sha: 874bd6c910
  plan: pour(grain_alcohol); mix
