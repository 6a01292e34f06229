risec: dev/149_Barbecued_Shredded_Beef
title: Barbecued Shredded Beef
ingredients:
- roast
- onions
- worcestershire sauce
- liquid smoke
- garlic powder
- salt
- pepper
- beer
- water
- barbecue sauce
sentences:
- span: [3, 49]
  sha: 3a2f487457
  plan: preheat(275F)
- span: [53, 121]
  sha: 06a452a390
  plan: pour(roast); sprinkle(onions)
- span: [125, 217]
  sha: a236a774af
  plan: pour(worcestershire_sauce); pour(liquid_smoke); pour(garlic_powder); pour(salt); pour(pepper); mix
- span: [221, 264]
  sha: 13841d23f7
  plan: pour(beer); mix; scrape
- span: [268, 297]
  sha: 8036537f9d
  plan: pour(water)
- span: [301, 374]
  sha: ea7f12bb02
  plan: human; bake(4h, 275F)
- span: [378, 456]
  sha: 2585e50ee9
  plan: human; pour(barbecue_sauce); mix
