risec: train/059_Fancy_Brussels_Sprouts
title: Fancy Brussels Sprouts
ingredients:
- parsley
- sugar
- salt
- brussels sprouts
- water chestnuts
- butter
sentences:
- span: [3, 82]
  sha: c1ce4bd152
  plan: human
- span: [86, 107]
  sha: 92ead535da
  plan: pour(brussels_sprouts)
- span: [111, 167]
  sha: 8ea6c3145f
  plan: human
- span: [171, 216]
  sha: d2ec963bda
  plan: pour(water_chestnuts); pour(butter); human
