risec: train/091_Garlic_Butter
title: Garlic Butter
ingredients:
- butter
- garlic
- parmesan cheese
- garlic salt
- italian seasoning
- pepper
- paprika
sentences:
- span: [3, 79]
  sha: a9d3bfa452
  plan: pour(butter); pour(garlic); pour(parmesan_cheese); mix
- span: [83, 146]
  sha: b3ad25e781
  plan: sprinkle(garlic_salt); sprinkle(italian_seasoning); sprinkle(pepper); sprinkle(paprika)
