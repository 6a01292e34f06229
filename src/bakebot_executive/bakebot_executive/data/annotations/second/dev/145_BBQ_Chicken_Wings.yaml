risec: dev/145_BBQ_Chicken_Wings
title: BBQ Chicken Wings
ingredients:
- teriyaki sauce
- oyster sauce
- soy sauce
- ketchup
- garlic powder
- gin
- liquid smoke
- sugar
- chicken wings
- honey
sentences:
- span: [3, 122]
  sha: 7d050c5a57
  plan: pour(teriyaki_sauce); pour(oyster_sauce); pour(soy_sauce); pour(ketchup); pour(garlic_powder); pour(gin);
    pour(liquid_smoke); pour(sugar); mix
- span: [126, 224]
  sha: 06a94f4525
  plan: pour(chicken_wings); human; refrigerate(8h)
- span: [228, 259]
  sha: be042e65ea
  plan: human
- span: [263, 291]
  sha: 80e404a7b3
  plan: human
- span: [295, 350]
  sha: d64a210ac3
  plan: human
- span: [354, 437]
  sha: d1bc6c94a8
  plan: human
- span: [441, 497]
  sha: d92ed9448f
  plan: human
