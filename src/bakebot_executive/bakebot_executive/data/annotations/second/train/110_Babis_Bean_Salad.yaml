risec: train/110_Babis_Bean_Salad
title: Babis Bean Salad
ingredients:
- beans
- celery
- carrots
- parsley
- white onion
- mint
- olive oil
- orange juice
- lemon juice
- garlic
- coriander
- salt
- pepper
- brown sugar
sentences:
- span: [3, 77]
  sha: c7e7991689
  plan: pour(beans)
- span: [81, 108]
  sha: f00a224ae0
  plan: human
- span: [112, 189]
  sha: 6e5d9858cf
  plan: human
- span: [193, 211]
  sha: d3a11ebb92
  plan: place(mixing_bowl); cool
- span: [215, 270]
  sha: 92d1ed1098
  plan: ''
  reason: adds nothing
- span: [274, 345]
  sha: 3a45817f5d
  plan: pour(celery); pour(carrots); pour(parsley); pour(white_onion); pour(mint); mix
- span: [349, 480]
  sha: 7679f61674
  plan: pour(olive_oil); pour(orange_juice); pour(lemon_juice); pour(garlic); pour(coriander); pour(salt); pour(pepper);
    pour(brown_sugar); mix
- span: [484, 556]
  sha: 37d952f915
  plan: human
- span: [560, 587]
  sha: e5c1e5e820
  plan: human; cool
- span: [592, 678]
  sha: 2a76da5f3a
  plan: refrigerate(1h)
