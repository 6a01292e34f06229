risec: train/035_Delicious_Artichoke_Dip
title: Delicious Artichoke Dip
ingredients:
- mayonnaise
- sour cream
- parmesan cheese
- onion
- artichoke hearts
- lemon juice
- salt
- pepper
sentences:
- span: [3, 49]
  sha: 7fed6355d5
  plan: preheat(400F)
- span: [53, 148]
  sha: a0e3836fdc
  plan: pour(mayonnaise); pour(sour_cream); pour(parmesan_cheese); pour(onion); mix
- span: [152, 243]
  sha: d78beae6b5
  plan: pour(artichoke_hearts); pour(lemon_juice); pour(salt); pour(pepper); mix
- span: [247, 289]
  sha: 76ff8e525e
  plan: scrape
- span: [293, 375]
  sha: 6741de690a
  plan: bake(20m, 400F)
