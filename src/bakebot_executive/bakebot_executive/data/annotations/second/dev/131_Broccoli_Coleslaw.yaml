risec: dev/131_Broccoli_Coleslaw
title: Broccoli Coleslaw
ingredients:
- oil
- vinegar
- sugar
- seasoning
- ramen noodles
- broccoli
- carrots
- green onions
- sunflower seeds
sentences:
- span: [3, 95]
  sha: 757d73dd5b
  plan: pour(oil); pour(vinegar); pour(sugar); pour(seasoning); mix
- span: [99, 171]
  sha: d2a0539be9
  plan: mix; refrigerate(1h)
- span: [175, 251]
  sha: 4888824b62
  plan: pour(broccoli); pour(carrots); pour(green_onions); pour(sunflower_seeds); mix
- span: [255, 287]
  sha: 68968c5c83
  plan: human; pour(ramen_noodles); mix
- span: [291, 348]
  sha: 418217fcbd
  plan: ''
  reason: note
