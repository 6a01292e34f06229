risec: train/085_Apple_Butter_V
title: Apple Butter V
ingredients:
- apples
- cider
- sugar
- cinnamon
- cloves
sentences:
- span: [3, 36]
  sha: 310ed7d951
  plan: pour(apples)
- span: [40, 58]
  sha: c780014df6
  plan: pour(cider)
- span: [62, 128]
  sha: fcc89a2a99
  plan: human
- span: [132, 179]
  sha: 153672a028
  plan: human
- span: [183, 255]
  sha: 6b1e12f1a3
  plan: human; mix
- span: [259, 297]
  sha: ff2c568817
  plan: pour(sugar); pour(cinnamon); pour(cloves); mix
- span: [301, 379]
  sha: de618bf3a6
  plan: human; mix
- span: [383, 434]
  sha: 675d419121
  plan: human
- span: [438, 498]
  sha: dbd3fc3ea0
  plan: refrigerate()
