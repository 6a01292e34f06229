risec: train/087_Cabin_Hash
title: Cabin Hash
ingredients:
- potatoes
- ham
- onion
- butter
- broccoli
- salt
- pepper
sentences:
- span: [3, 119]
  sha: 62e4efef10
  plan: human
- span: [123, 150]
  sha: 4a65a7e578
  plan: pour(broccoli); human
- span: [154, 182]
  sha: 6eb24d41b7
  plan: sprinkle(salt); sprinkle(pepper)
- span: [186, 219]
  sha: 15313bf9f9
  plan: human
