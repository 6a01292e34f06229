risec: train/106_Festive_Shortbread_Logs
title: Festive Shortbread Logs
ingredients:
- butter
- confectioners sugar
- vanilla
- flour
- chocolate chips
- shortening
- walnuts
sentences:
- span: [3, 59]
  sha: 3c76d7c0a2
  plan: pour(butter); pour(confectioners_sugar); mix
- span: [63, 75]
  sha: 19d3e97e40
  plan: pour(vanilla)
- span: [79, 109]
  sha: 4f0db7d978
  plan: pour(flour); mix
- span: [113, 185]
  sha: 2bf127ecbc
  plan: human
- span: [189, 236]
  sha: 34b8f94f99
  plan: scrape
- span: [240, 325]
  sha: 095e9457f4
  plan: bake(9m, 350F)
- span: [329, 380]
  sha: 70d4aa40bf
  plan: cool(2m)
- span: [384, 465]
  sha: e0b028d12d
  plan: human
- span: [469, 512]
  sha: 93cb4604b8
  plan: human
- span: [517, 593]
  sha: faa13d2d5a
  plan: human; sprinkle(walnuts)
