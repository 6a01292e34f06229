risec: train/008_Chocolate_Hazelnut_Fruit_Crepes
title: Chocolate Hazelnut Fruit Crepes
ingredients:
- chocolate hazelnut
- crepe
- banana
- whipped cream
sentences:
- span: [3, 56]
  sha: ba0e69440c
  plan: human
- span: [60, 112]
  sha: '2372690015'
  plan: human
- span: [116, 170]
  sha: 4014437b42
  plan: human
- span: [174, 212]
  sha: 282a1b5564
  plan: human
- span: [216, 272]
  sha: 27a70b7692
  plan: human; sprinkle(whipped_cream)
