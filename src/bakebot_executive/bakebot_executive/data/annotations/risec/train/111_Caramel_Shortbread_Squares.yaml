risec: train/111_Caramel_Shortbread_Squares
title: Caramel Shortbread Squares
ingredients:
- butter
- white sugar
- flour
- brown sugar
- corn syrup
- sweetened condensed milk
- chocolate
sentences:
- span: [3, 33]
  sha: a3e259f661
  plan: preheat(350F)
- span: [37, 146]
  sha: b53b0df926
  plan: pour(butter); pour(white_sugar); pour(flour); mix
- span: [150, 182]
  sha: bd64e7559b
  plan: scrape
- span: [186, 206]
  sha: 83fb3536ac
  plan: bake(20m)
- span: [210, 311]
  sha: dd9bf1f366
  plan: pour(brown_sugar); pour(corn_syrup); pour(sweetened_condensed_milk); mix
- span: [315, 331]
  sha: c0bc04f87e
  plan: human
- span: [335, 366]
  sha: f5a8ec645f
  plan: human
- span: [370, 447]
  sha: ac0f44a341
  plan: human; mix
- span: [451, 488]
  sha: 956676e909
  plan: scrape
- span: [493, 522]
  sha: 603578b0a9
  plan: cool
- span: [527, 570]
  sha: b4aba69e29
  plan: human; pour(chocolate)
- span: [575, 602]
  sha: d0d60d9ab9
  plan: human
- span: [607, 613]
  sha: fa1138d883
  plan: refrigerate
- span: [618, 673]
  sha: 831b9f3617
  plan: human
