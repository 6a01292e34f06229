risec: dev/138_Fruited_Ice_Cream
title: Fruited Ice Cream
ingredients:
- condensed milk
- milk
- cream
- vanilla
- salt
- fruit
sentences:
- span: [3, 103]
  sha: 9b88cd630e
  plan: pour(condensed_milk); pour(milk); pour(cream); pour(vanilla); pour(salt); pour(fruit); mix
- span: [107, 153]
  sha: 248024ae31
  plan: refrigerate
