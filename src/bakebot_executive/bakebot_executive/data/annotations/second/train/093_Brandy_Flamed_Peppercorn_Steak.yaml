risec: train/093_Brandy_Flamed_Peppercorn_Steak
title: Brandy Flamed Peppercorn Steak
ingredients:
- peppercorns
- steaks
- lemon pepper
- salt
- butter
- garlic
- wine
- brandy
- green onion
- shallot
- cream
- sugar
sentences:
- span: [3, 59]
  sha: 1540d49b94
  plan: human
- span: [63, 100]
  sha: 6025ab0b96
  plan: sprinkle(lemon_pepper); sprinkle(salt)
- span: [104, 157]
  sha: 108b3c48c9
  plan: human
- span: [161, 208]
  sha: 6c1e167533
  plan: pour(garlic); pour(wine); mix; human
- span: [212, 300]
  sha: 03e3f62d39
  plan: pour(steaks); human
- span: [304, 323]
  sha: 2d2671ced6
  plan: human
- span: [327, 385]
  sha: e4e7dd1dd1
  plan: pour(brandy); human
- span: [389, 413]
  sha: c9cbbc33e0
  plan: human
- span: [417, 502]
  sha: 7275bcf05b
  plan: sprinkle(green_onion); sprinkle(shallot); pour(cream)
- span: [507, 539]
  sha: 015d384252
  plan: human; mix
- span: [544, 570]
  sha: 4ab20068ca
  plan: human
- span: [575, 623]
  sha: 36d0c758cf
  plan: pour(sugar); mix; human
