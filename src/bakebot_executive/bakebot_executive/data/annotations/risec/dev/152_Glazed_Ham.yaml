risec: dev/152_Glazed_Ham
title: Glazed Ham
ingredients:
- ham
- water
- honey
- brown sugar
- liquid smoke
- worcestershire sauce
- cloves
sentences:
- span: [3, 53]
  sha: 1b7b8745e7
  plan: preheat(275F)
- span: [57, 85]
  sha: 07c9106787
  plan: pour(ham)
- span: [89, 121]
  sha: 10f6460369
  plan: pour(water)
- span: [125, 156]
  sha: a7607025b8
  plan: human
- span: [160, 227]
  sha: bb012fed19
  plan: bake(6h)
- span: [231, 284]
  sha: 9a2212fa20
  plan: human
- span: [288, 364]
  sha: 6bd209b17a
  plan: human
- span: [368, 420]
  sha: 97d0daa2ca
  plan: human
- span: [424, 541]
  sha: 6f70ab304d
  plan: pour(honey); pour(brown_sugar); pour(liquid_smoke); pour(worcestershire_sauce); pour(cloves); mix
- span: [546, 599]
  sha: 6a15d3d1f0
  plan: scrape; human
- span: [604, 668]
  sha: 365bc8c440
  plan: ''
  reason: note
- span: [673, 729]
  sha: 487b616bed
  plan: bake(30m)
- span: [734, 774]
  sha: 2f20a13198
  plan: wait(10m)
