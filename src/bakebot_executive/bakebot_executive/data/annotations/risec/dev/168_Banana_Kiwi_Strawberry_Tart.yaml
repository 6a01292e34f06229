risec: dev/168_Banana_Kiwi_Strawberry_Tart
title: Banana Kiwi Strawberry Tart
ingredients:
- flour
- light brown sugar
- cinnamon
- salt
- butter
- ice water
- milk
- egg whites
- sugar
- vanilla
sentences:
- span: [3, 77]
  sha: 98a1d3523a
  plan: pour(flour); pour(light_brown_sugar); pour(cinnamon); pour(salt); mix
- span: [81, 141]
  sha: 5182beba2b
  plan: pour(butter); mix
- span: [145, 230]
  sha: 10bd1b7d10
  plan: sprinkle(ice_water); mix
- span: [234, 272]
  sha: 0bff6df421
  plan: human
- span: [276, 303]
  sha: 38b4e0f941
  plan: refrigerate(30m)
- span: [307, 383]
  sha: 15fd3db62c
  plan: human
- span: [387, 468]
  sha: 15fb699356
  plan: pour(egg_whites); pour(sugar); pour(milk); mix
- span: [472, 528]
  sha: 566edd0b9f
  plan: mix
- span: [532, 648]
  sha: 9b85eabdcc
  plan: human; mix
- span: [653, 695]
  sha: 8f8dc0ad7e
  plan: human; pour(vanilla); mix
- span: [700, 725]
  sha: 98e719217f
  plan: cool
- span: [730, 777]
  sha: 4be3d60d17
  plan: preheat(375F)
- span: [782, 840]
  sha: f821973dc3
  plan: grease
- span: [845, 913]
  sha: a2d9888e22
  plan: human
- span: [918, 969]
  sha: 58b76d140e
  plan: scrape
- span: [974, 1024]
  sha: 046e9241a6
  plan: human
- span: [1029, 1093]
  sha: 8cf40016c2
  plan: bake(15m)
- span: [1098, 1141]
  sha: e5e4fb3729
  plan: human; cool
- span: [1146, 1187]
  sha: 7dd523637f
  plan: human
- span: [1192, 1236]
  sha: 8b9ee56427
  plan: bake(18m)
- span: [1241, 1281]
  sha: 0155b2b7b7
  plan: cool
- span: [1286, 1306]
  sha: 0f4c3d6c1c
  plan: refrigerate(8h)
