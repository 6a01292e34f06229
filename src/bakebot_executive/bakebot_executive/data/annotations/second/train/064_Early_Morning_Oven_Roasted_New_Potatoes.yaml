risec: train/064_Early_Morning_Oven_Roasted_New_Potatoes
title: Early Morning Oven Roasted New Potatoes
ingredients:
- butter
- rosemary
- salt
- pepper
- potatoes
sentences:
- span: [3, 49]
  sha: bae053f580
  plan: preheat(450F)
- span: [53, 87]
  sha: 53b5abc1c3
  plan: human
- span: [91, 125]
  sha: 035e1c4423
  plan: pour(rosemary); pour(salt); pour(pepper); mix
- span: [129, 173]
  sha: 6eed873b0c
  plan: human
- span: [177, 232]
  sha: beeefa8e85
  plan: pour(potatoes)
- span: [236, 325]
  sha: a20845c34e
  plan: bake(20m)
- span: [329, 391]
  sha: a405e53d96
  plan: human
