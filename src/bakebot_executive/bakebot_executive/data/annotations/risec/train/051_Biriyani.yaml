risec: train/051_Biriyani
title: Biriyani
ingredients:
- olive oil
- yogurt
- vinegar
- onion
- garlic
- ginger paste
- green chile peppers
- tomatoes
- garam masala
- mint
- salt
- pepper
- cilantro
- chicken
- rice
- bay leaf
- green cardamom
- black cardamom
- cinnamon
- food coloring
sentences:
- span: [3, 58]
  sha: f3e0c53ad5
  plan: human
- span: [62, 92]
  sha: b876f34839
  plan: pour(yogurt); pour(vinegar); mix
- span: [96, 150]
  sha: b3469e6336
  plan: pour(onion); human
- span: [154, 221]
  sha: a9da3172b0
  plan: pour(garlic); pour(ginger_paste); pour(green_chile_peppers); pour(tomatoes); mix
- span: [225, 265]
  sha: e515e98910
  plan: human; mix
- span: [269, 343]
  sha: 65b81a534c
  plan: sprinkle(garam_masala); sprinkle(mint); sprinkle(salt); sprinkle(pepper); pour(cilantro); mix
- span: [347, 380]
  sha: 6015aa9ca0
  plan: pour(chicken)
- span: [384, 505]
  sha: fcd46bea47
  plan: human; mix
- span: [509, 559]
  sha: 56a843399c
  plan: human
- span: [564, 630]
  sha: ed1b0c4236
  plan: pour(bay_leaf); pour(green_cardamom); pour(black_cardamom); pour(cinnamon); mix
- span: [635, 661]
  sha: 172d3a8b5c
  plan: ''
  reason: repeat (salt already added)
- span: [666, 715]
  sha: 3b23c4b469
  plan: human
- span: [720, 807]
  sha: 58e4c1b470
  plan: human
- span: [812, 862]
  sha: d9c4a7e6cf
  plan: sprinkle(food_coloring); mix
