risec: train/024_Awesome_Turkey_Sandwich
title: Awesome Turkey Sandwich
ingredients:
- mayonnaise
- toast
- mustard
- turkey
- guacamole
- salad greens
- bean sprouts
- avocado
- cheese
- tomato
sentences:
- span: [3, 77]
  sha: ed5090479e
  plan: human
- span: [81, 119]
  sha: ec1faae48f
  plan: human
- span: [123, 156]
  sha: d3abd4b18b
  plan: human
- span: [160, 219]
  sha: d13af06c2b
  plan: human
- span: [223, 297]
  sha: 9230fb4064
  plan: human
