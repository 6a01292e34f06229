risec: train/041_Gelatin_Fruit_Salad
title: Gelatin Fruit Salad
ingredients:
- applesauce
- gelatin
- soda
- pineapple
sentences:
- span: [3, 45]
  sha: fb9fbe4fc6
  plan: human
- span: [49, 103]
  sha: cb7b393c7b
  plan: human; pour(gelatin); mix
- span: [107, 137]
  sha: d150d660ae
  plan: pour(soda); pour(pineapple)
- span: [141, 164]
  sha: 31faf91483
  plan: refrigerate()
