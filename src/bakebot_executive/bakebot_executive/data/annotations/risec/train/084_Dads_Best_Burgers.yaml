risec: train/084_Dads_Best_Burgers
title: Dads Best Burgers
ingredients:
- beef
- sausage
sentences:
- span: [3, 50]
  sha: 0b4ae8131b
  plan: ''
  reason: unnamed ingredients
- span: [54, 102]
  sha: adab9d1d68
  plan: pour(beef); pour(sausage); mix
- span: [106, 131]
  sha: 89b999161e
  plan: human
- span: [135, 227]
  sha: 15a5e3caea
  plan: human
- span: [231, 245]
  sha: 38f775c0cf
  plan: human
