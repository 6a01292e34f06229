risec: train/034_A_Very_Intense_Fruit_Smoothie
title: A Very Intense Fruit Smoothie
ingredients:
- frozen fruit
- canned fruit
- honey
sentences:
- span: [3, 62]
  sha: 05aa3ea435
  plan: pour(frozen_fruit); pour(canned_fruit); pour(honey); mix
- span: [66, 85]
  sha: 66c19720ce
  plan: mix
