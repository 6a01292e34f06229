risec: train/038_Beths_Spicy_Oatmeal_Raisin_Cookies
title: Beths Spicy Oatmeal Raisin Cookies
ingredients:
- butter
- butter flavored shortening
- brown sugar
- white sugar
- eggs
- vanilla
- flour
- baking soda
- cinnamon
- cloves
- salt
- oats
- raisins
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 182]
  sha: b0a30ba452
  plan: pour(butter); pour(butter_flavored_shortening); pour(brown_sugar); pour(white_sugar); pour(eggs); pour(vanilla);
    mix
- span: [186, 274]
  sha: 5c888f081e
  plan: pour(flour); pour(baking_soda); pour(cinnamon); pour(cloves); pour(salt); mix; mix
- span: [278, 307]
  sha: b95a5a517e
  plan: pour(oats); pour(raisins); mix
- span: [311, 369]
  sha: cfb98dca97
  plan: scrape
- span: [373, 418]
  sha: 8db17c5ffa
  plan: bake(10m)
- span: [422, 438]
  sha: fc12e0b119
  plan: ''
  reason: warning
- span: [442, 524]
  sha: d4e7089048
  plan: cool(2m)
- span: [528, 556]
  sha: b3ceab5fc2
  plan: human
