risec: train/001_Broccoli_Cheese_Crepes
title: Broccoli Cheese Crepes
ingredients:
- eggs
- water
- flour
- salt
- onion
- butter
- milk
- cheese
- mustard
- worcestershire sauce
- pepper
- broccoli
sentences:
- span: [3, 68]
  sha: 2fe899cee1
  plan: pour(eggs); pour(water); pour(flour); pour(salt); mix
- span: [72, 129]
  sha: bf746199f4
  plan: human; mix; wait(15m)
- span: [133, 200]
  sha: 88b2383036
  plan: human
- span: [204, 232]
  sha: 704b4cc67f
  plan: mix
- span: [236, 259]
  sha: 54ea7d3f7d
  plan: pour(milk); mix
- span: [263, 374]
  sha: 9a70965518
  plan: human; mix; human; mix
- span: [378, 397]
  sha: 2d2671ced6
  plan: human
- span: [401, 495]
  sha: 4eea441446
  plan: pour(cheese); pour(mustard); pour(worcestershire_sauce); pour(pepper); mix
- span: [499, 516]
  sha: 42effa44e5
  plan: pour(broccoli); mix
- span: [521, 538]
  sha: d3c2fc66f6
  plan: human
- span: [543, 643]
  sha: 4efeb2ffad
  plan: human
- span: [648, 688]
  sha: f2cee31897
  plan: human
- span: [693, 756]
  sha: 1a3489db4d
  plan: human
- span: [761, 783]
  sha: 69fbaf17bd
  plan: human
- span: [788, 845]
  sha: 905a242e21
  plan: human
- span: [850, 917]
  sha: 7573f29dc2
  plan: human
- span: [922, 978]
  sha: d5839f76a2
  plan: scrape
- span: [983, 1014]
  sha: 839c24877d
  plan: ''
  reason: already added
- span: [1019, 1095]
  sha: 001e1c9cd2
  plan: bake(5m, 350F)
