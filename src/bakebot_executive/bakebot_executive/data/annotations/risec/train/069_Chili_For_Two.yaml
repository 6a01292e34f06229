risec: train/069_Chili_For_Two
title: Chili For Two
ingredients:
- beef
- onion
- garlic
sentences:
- span: [3, 99]
  sha: 37091ffc68
  plan: human; drain(beef)
- span: [103, 154]
  sha: a22f81b5f4
  plan: human
- span: [158, 230]
  sha: f2070e1144
  plan: human
