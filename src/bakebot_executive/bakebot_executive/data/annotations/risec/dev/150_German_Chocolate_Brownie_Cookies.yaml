risec: dev/150_German_Chocolate_Brownie_Cookies
title: German Chocolate Brownie Cookies
ingredients:
- brown sugar
- shortening
- water
- vanilla
- eggs
- flour
- cocoa
- salt
- baking soda
- chocolate chips
- evaporated milk
- white sugar
- egg yolks
- pecans
- coconut
sentences:
- span: [3, 88]
  sha: 9f1e93dc43
  plan: pour(brown_sugar); pour(shortening); pour(water); pour(vanilla); mix
- span: [92, 123]
  sha: 75c0cbd41b
  plan: pour(eggs); mix
- span: [127, 188]
  sha: 8d49ded0d7
  plan: pour(flour); pour(cocoa); pour(salt); pour(baking_soda); mix
- span: [192, 249]
  sha: 57d7115c08
  plan: mix
- span: [253, 277]
  sha: 8b5e66d69b
  plan: pour(chocolate_chips); mix
- span: [281, 367]
  sha: 96d0671f39
  plan: scrape
- span: [371, 416]
  sha: 56fe039ef3
  plan: bake()
- span: [420, 455]
  sha: d123be7179
  plan: cool(2m)
- span: [459, 506]
  sha: 71ea4c28b5
  plan: human; cool
- span: [511, 631]
  sha: 5b18b388fe
  plan: pour(evaporated_milk); pour(white_sugar); pour(egg_yolks); mix
- span: [636, 705]
  sha: ae5c080beb
  plan: pour(pecans); pour(coconut); mix
- span: [710, 752]
  sha: bd122a101b
  plan: cool; human
