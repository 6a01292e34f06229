risec: train/100_Fruit_Dip_2
title: Fruit Dip 2
ingredients:
- cream cheese
- marshmallow cream
- topping
- pineapple juice
sentences:
- span: [3, 73]
  sha: 34946e59ed
  plan: pour(cream_cheese); pour(marshmallow_cream); pour(topping); mix
- span: [77, 135]
  sha: a69e53bbd6
  plan: pour(pineapple_juice)
- span: [139, 156]
  sha: 63f1c220f9
  plan: refrigerate(1h)
