risec: dev/169_Broccoflower_Risotto_with_Wild_Mushrooms
title: Broccoflower Risotto with Wild Mushrooms
ingredients:
- butter
- broccoflower
- mushrooms
- onions
- garlic
- rice
- chicken stock
- nutmeg
- herbs
- salt
- pepper
- parmesan cheese
sentences:
- span: [3, 83]
  sha: 5033db343c
  plan: human
- span: [87, 130]
  sha: 0e7bdf98e6
  plan: human
- span: [134, 263]
  sha: e94f24ed04
  plan: human; pour(chicken_stock); mix
- span: [267, 372]
  sha: c5e79fb157
  plan: pour(nutmeg); pour(herbs); mix; sprinkle(salt); sprinkle(pepper)
- span: [376, 463]
  sha: 39ff49e092
  plan: pour(butter); pour(broccoflower); pour(mushrooms); pour(onions); pour(garlic); mix
- span: [467, 506]
  sha: 7591c02095
  plan: pour(parmesan_cheese); mix
