risec: dev/127_Cabbage_Rolls_II
title: Cabbage Rolls II
ingredients:
- cabbage leaves
- rice
- egg
- milk
- onion
- ground beef
- salt
- pepper
- tomato sauce
- brown sugar
- lemon juice
- worcestershire sauce
sentences:
- span: [3, 40]
  sha: d3341ce4c0
  plan: human
- span: [44, 81]
  sha: dfc07401d6
  plan: human; drain(cabbage_leaves)
- span: [85, 175]
  sha: 5b1991b25b
  plan: pour(rice); pour(egg); pour(milk); pour(onion); pour(ground_beef); pour(salt); pour(pepper); mix
- span: [179, 276]
  sha: 7586d0b827
  plan: human
- span: [280, 307]
  sha: 62faa80fb1
  plan: human
- span: [311, 406]
  sha: d4add06ca2
  plan: pour(tomato_sauce); pour(brown_sugar); pour(lemon_juice); pour(worcestershire_sauce); mix
- span: [410, 434]
  sha: 4d6982465f
  plan: human
- span: [438, 474]
  sha: 1c627930cc
  plan: human
