risec: train/096_Cucumber_Sandwiches
title: Cucumber Sandwiches
ingredients:
- cream cheese
- dressing mix
- bread
- cucumbers
sentences:
- span: [3, 52]
  sha: c5cac177cb
  plan: pour(cream_cheese); pour(dressing_mix); mix
- span: [56, 98]
  sha: 5ceb95e07c
  plan: human
- span: [102, 174]
  sha: f3300a7d1c
  plan: peel(cucumbers); slice(cucumbers); human
- span: [178, 203]
  sha: 38c91f7659
  plan: sprinkle(bread)
- span: [207, 225]
  sha: 4615e590a1
  plan: human
