risec: train/037_Baked_Aloha_Chicken
title: Baked Aloha Chicken
ingredients:
- lemon juice
- corn syrup
- soy sauce
- salt
- ginger
- corn oil
- pineapple
- chicken
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 153]
  sha: dfa32a52b3
  plan: pour(lemon_juice); pour(corn_syrup); pour(soy_sauce); pour(salt); pour(ginger); pour(corn_oil); mix
- span: [157, 203]
  sha: 821fdc94d0
  plan: pour(pineapple); mix
- span: [207, 289]
  sha: 0f7be52e79
  plan: pour(chicken); scrape
- span: [293, 447]
  sha: adbb723448
  plan: bake(30m); human; bake(20m)
- span: [451, 492]
  sha: a16f664ca4
  plan: human
