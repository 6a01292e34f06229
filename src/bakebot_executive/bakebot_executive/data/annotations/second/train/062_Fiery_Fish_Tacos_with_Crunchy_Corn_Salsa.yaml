risec: train/062_Fiery_Fish_Tacos_with_Crunchy_Corn_Salsa
title: Fiery Fish Tacos with Crunchy Corn Salsa
ingredients:
- corn
- red onion
- jicama
- red bell pepper
- cilantro
- lime juice
- lime zest
- cayenne pepper
- black pepper
- salt
- fillets
- olive oil
- corn tortillas
- sour cream
sentences:
- span: [3, 31]
  sha: 57ca18e017
  plan: human
- span: [35, 121]
  sha: ca0720508c
  plan: pour(corn); pour(red_onion); pour(jicama); pour(red_bell_pepper); pour(cilantro); mix
- span: [125, 153]
  sha: 6778737ee8
  plan: pour(lime_juice); pour(lime_zest); mix
- span: [157, 228]
  sha: dc607663ec
  plan: pour(cayenne_pepper); pour(black_pepper); pour(salt); mix
- span: [232, 291]
  sha: c4134c33df
  plan: human
- span: [295, 359]
  sha: dd7ba726d7
  plan: human
- span: [363, 450]
  sha: 7d86b6b2d0
  plan: sprinkle(fillets); sprinkle(sour_cream)
