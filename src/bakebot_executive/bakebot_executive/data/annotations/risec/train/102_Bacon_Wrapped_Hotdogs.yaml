risec: train/102_Bacon_Wrapped_Hotdogs
title: Bacon Wrapped Hotdogs
ingredients:
- bacon
- hot dogs
- brown sugar
sentences:
- span: [3, 56]
  sha: 85de7b26ba
  plan: human
- span: [60, 94]
  sha: 788c396f87
  plan: human
- span: [98, 144]
  sha: 07de8da167
  plan: pour(hot_dogs)
- span: [148, 233]
  sha: c34b200dc6
  plan: pour(brown_sugar); human
