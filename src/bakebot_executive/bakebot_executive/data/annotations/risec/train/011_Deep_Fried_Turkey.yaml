risec: train/011_Deep_Fried_Turkey
title: Deep Fried Turkey
ingredients:
- oil
- turkey
- creole seasoning
- onion
sentences:
- span: [3, 82]
  sha: 215d3efb95
  plan: human
- span: [86, 151]
  sha: 286a3f35ee
  plan: ''
  reason: warning
- span: [155, 203]
  sha: 2813649eb1
  plan: human
- span: [207, 262]
  sha: 2c8bb077c2
  plan: human
- span: [266, 314]
  sha: d3bb9e896e
  plan: human
- span: [318, 419]
  sha: 2624e0e2e0
  plan: human
- span: [423, 472]
  sha: ca41b060eb
  plan: human
- span: [476, 529]
  sha: 834592b898
  plan: ''
  reason: note
- span: [533, 593]
  sha: cb880a52a5
  plan: human
- span: [598, 730]
  sha: d2a68f97f9
  plan: human
- span: [735, 786]
  sha: 487178474d
  plan: human
- span: [791, 916]
  sha: 429e4303cb
  plan: human
- span: [921, 968]
  sha: 1710b9cf23
  plan: human
