risec: dev/133_Cosmopolitan
title: Cosmopolitan
ingredients:
- ice
- lime twist
sentences:
- span: [3, 59]
  sha: 16144ac745
  plan: pour(ice)
- span: [63, 133]
  sha: 67572eb89f
  plan: mix; human
- span: [137, 163]
  sha: f4476959a6
  plan: sprinkle(lime_twist)
