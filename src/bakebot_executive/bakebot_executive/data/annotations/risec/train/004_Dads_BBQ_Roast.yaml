risec: train/004_Dads_BBQ_Roast
title: Dads BBQ Roast
ingredients:
- mustard
- onion soup mix
- roast
sentences:
- span: [3, 64]
  sha: c0a1939c81
  plan: pour(mustard); pour(onion_soup_mix); mix
- span: [68, 119]
  sha: 85fee2dfdd
  plan: human
- span: [123, 178]
  sha: fa05b2262b
  plan: human
- span: [182, 233]
  sha: 7f3b4dff1d
  plan: human
- span: [237, 404]
  sha: f7423eaef8
  plan: human
- span: [408, 451]
  sha: 0c05afeff2
  plan: human
- span: [455, 521]
  sha: ba54b7e3b6
  plan: human
- span: [525, 565]
  sha: c237919071
  plan: human
- span: [569, 700]
  sha: b37db0d570
  plan: human
- span: [705, 751]
  sha: 3f32f41572
  plan: wait(10m)
- span: [756, 888]
  sha: 20d714f252
  plan: human
