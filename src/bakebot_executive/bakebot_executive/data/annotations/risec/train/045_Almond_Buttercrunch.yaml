risec: train/045_Almond_Buttercrunch
title: Almond Buttercrunch
ingredients:
- butter
- sugar
- almonds
- chocolate chips
sentences:
- span: [3, 84]
  sha: 573efe6dc4
  plan: pour(butter); pour(sugar); pour(almonds); mix
- span: [88, 151]
  sha: a931858a01
  plan: mix
- span: [155, 293]
  sha: 8ba797d26c
  plan: human
- span: [297, 337]
  sha: 53f25398a3
  plan: scrape
- span: [341, 459]
  sha: 9358c3b1ab
  plan: sprinkle(chocolate_chips); human
- span: [463, 544]
  sha: 985646d5e6
  plan: cool; human
