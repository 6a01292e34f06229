risec: train/044_Chicken_Pot_Pie_II_2
title: Chicken Pot Pie II 2
ingredients:
- chicken breasts
- salt
- pepper
- garlic powder
- potatoes
- celery
- onion
- oil
- frozen vegetables
- flour
- chicken broth
- pie shell
sentences:
- span: [3, 94]
  sha: e73208612f
  plan: human; pour(chicken_breasts)
- span: [98, 141]
  sha: ab1a0fae24
  plan: pour(salt); pour(pepper); pour(garlic_powder)
- span: [145, 165]
  sha: 672dabd021
  plan: cool
- span: [169, 215]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [219, 296]
  sha: dfff350346
  plan: human; cut(potatoes); human
- span: [300, 320]
  sha: 615032199d
  plan: drain(potatoes)
- span: [324, 364]
  sha: f6e68cd375
  plan: human; cut(celery)
- span: [368, 398]
  sha: cd5f57822e
  plan: cut(onion)
- span: [402, 512]
  sha: e7bc83e665
  plan: human
- span: [517, 570]
  sha: f78afbd8a2
  plan: pour(frozen_vegetables); human
- span: [575, 611]
  sha: b10d181163
  plan: pour(flour); human
- span: [616, 654]
  sha: 7f6a3a21ff
  plan: pour(chicken_broth); human
- span: [659, 699]
  sha: 61dd2ab976
  plan: pour(potatoes)
- span: [704, 787]
  sha: a0b434087a
  plan: human
- span: [792, 821]
  sha: 56bc7c903c
  plan: ''
  reason: already added
- span: [826, 898]
  sha: 9116a8cee6
  plan: scrape; human
- span: [903, 990]
  sha: f55de823f3
  plan: human
- span: [995, 1095]
  sha: 594dacea0a
  plan: bake(45m, 350F)
