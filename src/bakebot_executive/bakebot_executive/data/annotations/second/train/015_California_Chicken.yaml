risec: train/015_California_Chicken
title: California Chicken
ingredients:
- oil
- chicken
- onion
- salt
- pepper
- tomato
- cheese
- avocado
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 99]
  sha: 69304de0c2
  plan: human; pour(chicken); pour(onion)
- span: [103, 167]
  sha: 93e7733378
  plan: human
- span: [171, 200]
  sha: 56bc7c903c
  plan: pour(salt); pour(pepper)
- span: [204, 311]
  sha: 1eef7a5782
  plan: scrape; sprinkle(tomato); sprinkle(cheese)
- span: [315, 370]
  sha: 59154fa068
  plan: bake(10m)
- span: [374, 466]
  sha: 962a970863
  plan: pour(avocado); human
