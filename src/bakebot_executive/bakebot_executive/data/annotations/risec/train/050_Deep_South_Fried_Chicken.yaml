risec: train/050_Deep_South_Fried_Chicken
title: Deep South Fried Chicken
ingredients:
- shortening
- flour
- salt
- pepper
- chicken
sentences:
- span: [3, 75]
  sha: 363d3bfab6
  plan: human
- span: [79, 143]
  sha: f1ff96b8e3
  plan: pour(flour); pour(salt); pour(pepper); mix
- span: [147, 222]
  sha: 44a4830e06
  plan: pour(chicken); mix
- span: [226, 287]
  sha: e04155f3e7
  plan: human
- span: [291, 385]
  sha: 44eafe5603
  plan: human
- span: [389, 449]
  sha: e46d60663e
  plan: human
- span: [453, 502]
  sha: f219577afd
  plan: human
- span: [506, 593]
  sha: eadabec94f
  plan: human
