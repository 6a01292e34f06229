risec: train/083_Frosted_Shortbread
title: Frosted Shortbread
ingredients:
- butter
- brown sugar
- egg yolk
- vanilla
- flour
- salt
- candy bar
- walnuts
sentences:
- span: [3, 50]
  sha: 2e1de3b9b6
  plan: pour(butter); pour(brown_sugar); mix
- span: [54, 89]
  sha: aaebf4eca1
  plan: pour(egg_yolk); pour(vanilla); mix
- span: [93, 140]
  sha: 7771f8afca
  plan: pour(flour); pour(salt); mix
- span: [144, 171]
  sha: 33981e51f8
  plan: scrape
- span: [175, 237]
  sha: efd8b2c685
  plan: bake(15m, 350F)
- span: [241, 287]
  sha: d4229fccb8
  plan: sprinkle(candy_bar)
- span: [291, 357]
  sha: 4db6796a10
  plan: wait(1m); human
- span: [361, 383]
  sha: 05360fcdf3
  plan: sprinkle(walnuts)
- span: [387, 392]
  sha: 590e9784ea
  plan: cool
- span: [397, 414]
  sha: c421948490
  plan: human
