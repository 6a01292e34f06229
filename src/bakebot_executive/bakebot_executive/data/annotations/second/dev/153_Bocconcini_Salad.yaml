risec: dev/153_Bocconcini_Salad
title: Bocconcini Salad
ingredients:
- mozzarella
- cherry tomatoes
- bell pepper
- celery
- endive
- arugula
- lemon juice
- olive oil
- salt
- pepper
- basil
sentences:
- span: [3, 107]
  sha: b5033bd2d4
  plan: pour(mozzarella); pour(cherry_tomatoes); pour(bell_pepper); pour(celery); pour(endive); pour(arugula); mix
- span: [111, 218]
  sha: bdccadca4d
  plan: pour(lemon_juice); pour(olive_oil); mix; sprinkle(salt); sprinkle(pepper)
- span: [222, 293]
  sha: 58f82a9355
  plan: mix
- span: [297, 353]
  sha: 19adde3b34
  plan: sprinkle(basil); human
