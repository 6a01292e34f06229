risec: dev/163_Arroz_con_Pollo_II
title: Arroz con Pollo II
ingredients:
- oil
- chicken
- onion
- garlic
- green bell pepper
- tomato sauce
- saffron
- salt
- bouillon
- rice
- beer
- peas
- roasted red bell pepper
sentences:
- span: [3, 53]
  sha: 1f52bccbf2
  plan: human
- span: [57, 128]
  sha: 66d72b1ab6
  plan: human
- span: [132, 272]
  sha: cc062894e2
  plan: human; pour(tomato_sauce); pour(saffron); pour(salt); pour(bouillon); mix; pour(chicken)
- span: [276, 334]
  sha: 6ddba493ff
  plan: human; pour(rice); human
- span: [338, 423]
  sha: 397596839b
  plan: pour(beer); human
- span: [427, 502]
  sha: 04939c05a7
  plan: pour(peas); mix; sprinkle(roasted_red_bell_pepper)
