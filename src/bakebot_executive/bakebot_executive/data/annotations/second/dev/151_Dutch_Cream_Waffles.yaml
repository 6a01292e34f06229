risec: dev/151_Dutch_Cream_Waffles
title: Dutch Cream Waffles
ingredients:
- flour
- salt
- egg yolks
- cream
- egg whites
sentences:
- span: [3, 50]
  sha: 544dfffa3e
  plan: pour(flour); pour(salt); mix
- span: [54, 119]
  sha: 13e6f58dc3
  plan: pour(egg_yolks); mix; pour(cream)
- span: [123, 141]
  sha: 67ba25dca7
  plan: mix
- span: [145, 227]
  sha: 1ccf734583
  plan: mix; mix
- span: [231, 331]
  sha: ae0582a381
  plan: pour(egg_whites); mix
- span: [335, 359]
  sha: 1386eca1f8
  plan: mix
- span: [363, 434]
  sha: 85ddb83bcd
  plan: human
- span: [438, 491]
  sha: 865ad9b19e
  plan: human
