risec: dev/159_Dilled_Garlic
title: Dilled Garlic
ingredients:
- garlic
- dill
- cayenne pepper
- distilled white vinegar
- salt
sentences:
- span: [3, 107]
  sha: f227f87c0b
  plan: human
- span: [111, 173]
  sha: 0229ec6528
  plan: pour(distilled_white_vinegar); pour(salt); mix
- span: [177, 193]
  sha: c0bc04f87e
  plan: human
- span: [197, 295]
  sha: 6442861ef4
  plan: human
- span: [299, 343]
  sha: b0361985b8
  plan: human
- span: [347, 382]
  sha: 9182113a6e
  plan: human; refrigerate
