risec: train/019_Black_Bean_Lasagna_Rolls
title: Black Bean Lasagna Rolls
ingredients:
- lasagna noodles
- cheeses
- black beans
- salsa
- cilantro
sentences:
- span: [3, 91]
  sha: 25d2816d3c
  plan: human; drain(lasagna_noodles)
- span: [95, 149]
  sha: aaec536b4d
  plan: pour(cheeses); mix; mix
- span: [153, 204]
  sha: dd26fe1cd8
  plan: human
- span: [208, 253]
  sha: 572a7efd73
  plan: pour(black_beans)
- span: [257, 318]
  sha: a64aaf90e9
  plan: human
- span: [322, 425]
  sha: e928f6f926
  plan: scrape
- span: [429, 501]
  sha: dbc5d4f8cd
  plan: human; bake(25m, 350F)
- span: [505, 591]
  sha: 5dad03131b
  plan: sprinkle(salsa); sprinkle(cilantro)
