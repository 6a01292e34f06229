risec: train/123_Chicken_Fiesta_Salad
title: Chicken Fiesta Salad
ingredients:
- chicken
- fajita seasoning
- oil
- beans
- corn
- salsa
- greens
- onion
- tomato
sentences:
- span: [3, 52]
  sha: a2b2f76a01
  plan: human
- span: [56, 182]
  sha: 3c9ec03ca5
  plan: human
- span: [186, 264]
  sha: 1b0adcdd5c
  plan: pour(beans); pour(corn); pour(salsa); pour(fajita_seasoning); mix
- span: [268, 301]
  sha: 799fa74a87
  plan: human
- span: [305, 363]
  sha: cc775d0ca6
  plan: pour(greens); pour(onion); pour(tomato); mix
- span: [367, 431]
  sha: 06c13a97e0
  plan: sprinkle(chicken); human
