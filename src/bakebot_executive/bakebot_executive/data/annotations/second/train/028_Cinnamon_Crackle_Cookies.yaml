risec: train/028_Cinnamon_Crackle_Cookies
title: Cinnamon Crackle Cookies
ingredients:
- butter
- shortening
- sugar
- egg
- extracts
sentences:
- span: [3, 57]
  sha: e159704a9a
  plan: pour(butter); pour(shortening); pour(sugar); mix
- span: [61, 92]
  sha: 14b9041f39
  plan: pour(egg); pour(extracts); mix
- span: [96, 169]
  sha: 29e195e054
  plan: mix
- span: [173, 243]
  sha: 2e25ddb213
  plan: human; scrape
- span: [247, 312]
  sha: 8752a04459
  plan: bake(10m, 350F)
