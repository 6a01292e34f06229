risec: train/119_Doreens_Oriental_Swordfish_Steaks
title: Doreens Oriental Swordfish Steaks
ingredients:
- soy sauce
- vegetable oil
- sherry
- ginger root
- garlic
- swordfish steaks
sentences:
- span: [3, 93]
  sha: 5cd6a60f28
  plan: pour(soy_sauce); pour(vegetable_oil); pour(sherry); pour(ginger_root); pour(garlic); mix
- span: [97, 142]
  sha: e4116629f8
  plan: human
- span: [146, 214]
  sha: 5bf1a5dd76
  plan: pour(swordfish_steaks); mix
- span: [218, 299]
  sha: 5b149e1ce1
  plan: refrigerate; human
- span: [303, 364]
  sha: 59e8b943cb
  plan: human
- span: [368, 479]
  sha: 1e49f7e739
  plan: human
