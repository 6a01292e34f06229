risec: train/018_Easiest_Salad_Dressing
title: Easiest Salad Dressing
ingredients:
- mayonnaise
- milk
- salt
- pepper
sentences:
- span: [3, 83]
  sha: 8046ade4e2
  plan: pour(mayonnaise); pour(milk); pour(salt); pour(pepper); mix
- span: [87, 138]
  sha: 92db17c22f
  plan: mix; human
