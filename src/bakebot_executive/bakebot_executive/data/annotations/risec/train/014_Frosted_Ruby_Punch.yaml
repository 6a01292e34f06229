risec: train/014_Frosted_Ruby_Punch
title: Frosted Ruby Punch
ingredients:
- cranberry juice
- sugar
- lemon juice
- orange juice
- ginger ale
- sherbet
sentences:
- span: [3, 47]
  sha: 6feba314d2
  plan: pour(cranberry_juice)
- span: [51, 69]
  sha: 5c390c154a
  plan: refrigerate(8h)
- span: [73, 183]
  sha: f2c212f95c
  plan: pour(sugar); pour(lemon_juice); pour(orange_juice); mix; pour(ginger_ale); mix
- span: [187, 229]
  sha: 6777b4e850
  plan: human
- span: [233, 269]
  sha: 1660b3b619
  plan: pour(sherbet)
