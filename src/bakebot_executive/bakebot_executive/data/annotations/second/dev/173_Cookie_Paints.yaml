risec: dev/173_Cookie_Paints
title: Cookie Paints
ingredients:
- food coloring
- evaporated milk
sentences:
- span: [3, 68]
  sha: b3e98e89eb
  plan: pour(food_coloring); pour(evaporated_milk); mix
- span: [72, 123]
  sha: 3ac132d3a8
  plan: human
