risec: train/074_Eggplant_Mixed_Grill
title: Eggplant Mixed Grill
ingredients:
- olive oil
- parsley
- oregano
- basil
- vinegar
- kosher salt
- pepper
- garlic
- onion
- asparagus
- mushrooms
- eggplant
- red bell pepper
- yellow bell pepper
sentences:
- span: [3, 123]
  sha: a242409875
  plan: pour(olive_oil); pour(parsley); pour(oregano); pour(basil); pour(vinegar); pour(kosher_salt); pour(pepper);
    pour(garlic); mix
- span: [127, 229]
  sha: d0490bb3bf
  plan: pour(onion); pour(asparagus); pour(mushrooms); pour(eggplant); pour(red_bell_pepper); pour(yellow_bell_pepper)
- span: [233, 334]
  sha: c81d87e947
  plan: human
- span: [338, 366]
  sha: 80e404a7b3
  plan: human
- span: [370, 428]
  sha: 4b33edfe7d
  plan: human
