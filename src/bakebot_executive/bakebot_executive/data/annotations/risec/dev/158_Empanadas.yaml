risec: dev/158_Empanadas
title: Empanadas
ingredients:
- butter
- cream cheese
- flour
- jam
- water
- sugar
- cinnamon
sentences:
- span: [3, 77]
  sha: f6573de3e0
  plan: pour(butter); pour(cream_cheese); mix
- span: [81, 99]
  sha: 5cbb388cfa
  plan: pour(flour); mix
- span: [103, 205]
  sha: 2c0584509c
  plan: human; refrigerate(8h)
- span: [209, 280]
  sha: c0d333018a
  plan: human
- span: [284, 336]
  sha: 0d8f9a99c3
  plan: preheat(375F)
- span: [340, 364]
  sha: eacb6294c6
  plan: human
- span: [368, 409]
  sha: b8eb4e238d
  plan: human
- span: [413, 491]
  sha: f0a784b50f
  plan: human
- span: [495, 536]
  sha: 79db097ac1
  plan: human
- span: [541, 589]
  sha: 84869cc0ee
  plan: bake(15m)
- span: [594, 694]
  sha: 1ce058f3df
  plan: human
