risec: train/107_Broccoli_Chicken_Roli
title: Broccoli Chicken Roli
ingredients:
- chicken
- broccoli
- onions
- bell pepper
- cheese
- mayonnaise
- mustard
- salt
- pepper
- garlic
- crescent rolls
sentences:
- span: [3, 125]
  sha: a609e429ce
  plan: pour(chicken); pour(broccoli); pour(onions); pour(bell_pepper); pour(cheese); pour(mayonnaise); pour(mustard);
    pour(salt); pour(pepper); pour(garlic); mix
- span: [129, 146]
  sha: 7afc2cfaa5
  plan: mix
- span: [150, 196]
  sha: 7fed6355d5
  plan: preheat(400F)
- span: [200, 240]
  sha: 3ec27a9586
  plan: grease
- span: [244, 304]
  sha: 82505a748e
  plan: human
- span: [308, 461]
  sha: 2d7ef9bfaf
  plan: human
- span: [465, 541]
  sha: 8c5aca33e7
  plan: scrape
- span: [545, 629]
  sha: ce6312df48
  plan: human
- span: [633, 664]
  sha: b1c0d5813b
  plan: human
- span: [669, 728]
  sha: 74d07640f9
  plan: ''
  reason: description
- span: [733, 810]
  sha: 36c406e956
  plan: bake(25m)
