risec: train/010_Basic_Syrup_for_Sunset_Cooler
title: Basic Syrup for Sunset Cooler
ingredients:
- sugar
- water
- pandan leaves
sentences:
- span: [3, 59]
  sha: c84d0d628c
  plan: pour(sugar); pour(water); pour(pandan_leaves)
- span: [63, 127]
  sha: 4501929d98
  plan: human
- span: [131, 173]
  sha: b3b559ae74
  plan: human
- span: [177, 216]
  sha: 7f314a8040
  plan: cool
- span: [220, 268]
  sha: f96eeae983
  plan: human
