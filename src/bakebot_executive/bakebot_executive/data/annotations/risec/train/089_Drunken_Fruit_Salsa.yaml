risec: train/089_Drunken_Fruit_Salsa
title: Drunken Fruit Salsa
ingredients:
- mango
- strawberries
- kiwi
- jalapeno
- mint
- rum
sentences:
- span: [3, 84]
  sha: 24ba109274
  plan: pour(mango); pour(strawberries); pour(kiwi); pour(jalapeno); pour(mint); pour(rum); mix
- span: [88, 141]
  sha: 0a14e09558
  plan: refrigerate(1h); mix
