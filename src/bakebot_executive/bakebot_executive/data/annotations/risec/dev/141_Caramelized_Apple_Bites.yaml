risec: dev/141_Caramelized_Apple_Bites
title: Caramelized Apple Bites
ingredients:
- caramels
- light corn syrup
- apples
sentences:
- span: [3, 76]
  sha: a8ad6368f8
  plan: pour(caramels); pour(light_corn_syrup)
- span: [80, 142]
  sha: 4d9b502174
  plan: human
- span: [146, 240]
  sha: 3b04eff18d
  plan: pour(apples); mix
- span: [244, 273]
  sha: ea06a201a1
  plan: cool
