risec: train/047_1_Pot_3_Bean_Chicken_Stew
title: 1 Pot 3 Bean Chicken Stew
ingredients:
- oil
- chicken
- onions
- broth
- beans
- tomatoes
- celery
- carrots
- wine
- bay leaf
- herbs
- parsley
- cilantro
- salt
- pepper
sentences:
- span: [3, 42]
  sha: c208e4fd19
  plan: human
- span: [46, 75]
  sha: 75ef58fc48
  plan: human
- span: [79, 120]
  sha: 6c8ca886f4
  plan: human
- span: [124, 244]
  sha: 3d7830d31c
  plan: pour(broth); pour(beans); pour(tomatoes); pour(celery); pour(carrots); pour(wine); pour(bay_leaf); pour(herbs);
    pour(chicken); human
- span: [248, 315]
  sha: 89b0112927
  plan: pour(parsley); pour(cilantro); pour(salt); pour(pepper); human
