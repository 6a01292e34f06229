risec: train/112_Easy_Pavlova
title: Easy Pavlova
ingredients:
- egg whites
- sugar
- vanilla extract
- lemon juice
- cornstarch
- whipped cream
- kiwifruit
sentences:
- span: [3, 49]
  sha: f6b8193f98
  plan: preheat(300F)
- span: [53, 94]
  sha: 1072736bdb
  plan: grease
- span: [98, 142]
  sha: 098fa9fc03
  plan: human
- span: [146, 203]
  sha: 18c649b51f
  plan: pour(egg_whites); mix
- span: [207, 292]
  sha: c178ac2ad1
  plan: pour(sugar); mix
- span: [296, 324]
  sha: 1db2cb4445
  plan: mix
- span: [328, 409]
  sha: 16c064e624
  plan: ''
  reason: note
- span: [413, 490]
  sha: 7b8488ee52
  plan: ''
  reason: warning
- span: [494, 553]
  sha: 98a3c9f0c2
  plan: pour(vanilla_extract); pour(lemon_juice); pour(cornstarch); mix
- span: [558, 619]
  sha: 7d27870d10
  plan: scrape
- span: [624, 712]
  sha: d3d30a573e
  plan: human
- span: [717, 769]
  sha: d9bc59e86c
  plan: ''
  reason: description
- span: [774, 790]
  sha: ebafaf77ba
  plan: bake(1h)
- span: [795, 815]
  sha: 298975d05b
  plan: cool
- span: [820, 881]
  sha: ccb74a4f93
  plan: human
- span: [886, 959]
  sha: 60e17042c2
  plan: human
- span: [964, 1004]
  sha: c12071f19f
  plan: sprinkle(kiwifruit)
