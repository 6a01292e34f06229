risec: train/092_Cinnamon_Rolls_I
title: Cinnamon Rolls I
ingredients:
- water
- egg
- bread flour
- white sugar
- powdered milk
- salt
- butter
- yeast
- brown sugar
- ice cream
- cinnamon
sentences:
- span: [3, 159]
  sha: c8574d508d
  plan: pour(water); pour(egg); pour(bread_flour); pour(white_sugar); pour(powdered_milk); pour(salt); pour(butter);
    pour(yeast)
- span: [163, 205]
  sha: 24cd6dded3
  plan: human
- span: [209, 261]
  sha: 1b5653a67b
  plan: human
- span: [265, 344]
  sha: 7870b8602f
  plan: pour(brown_sugar); pour(ice_cream); human
- span: [348, 414]
  sha: 59a155f860
  plan: scrape
- span: [418, 464]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [468, 571]
  sha: a8488fdd44
  plan: human
- span: [575, 602]
  sha: 384388aaa2
  plan: human
- span: [606, 669]
  sha: 7cd326650e
  plan: human; sprinkle(cinnamon)
- span: [674, 715]
  sha: bfa670ce28
  plan: ''
  reason: already added
- span: [720, 743]
  sha: 9f51e16c77
  plan: human
- span: [748, 804]
  sha: 6d80b7d559
  plan: human
- span: [809, 863]
  sha: 6bb8c94163
  plan: wait(45m)
- span: [868, 961]
  sha: 00d299f7f4
  plan: bake(20m, 350F)
