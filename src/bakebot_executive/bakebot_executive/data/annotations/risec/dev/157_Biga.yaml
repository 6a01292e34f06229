risec: dev/157_Biga
title: Biga
ingredients:
- warm water
- yeast
- flour
- cold water
sentences:
- span: [3, 77]
  sha: 7c61017554
  plan: pour(warm_water); sprinkle(yeast)
- span: [81, 148]
  sha: c171fe6a4e
  plan: wait(15m)
- span: [152, 184]
  sha: 4319ffda50
  plan: pour(flour)
- span: [188, 260]
  sha: ff944c2991
  plan: human; pour(cold_water)
- span: [264, 375]
  sha: 078984202a
  plan: mix
- span: [379, 452]
  sha: 35d102d213
  plan: human; refrigerate(24h)
- span: [456, 500]
  sha: 14c7ba5f67
  plan: human
