risec: train/108_Baked_Fake_Steak_with_Gravy
title: Baked Fake Steak with Gravy
ingredients:
- ground beef
- saltine crackers
- milk
- garlic powder
- onion powder
- salt
- pepper
- flour
- oil
- water
- condensed soup
- gravy mix
sentences:
- span: [3, 76]
  sha: 51e5d8e993
  plan: pour(ground_beef); pour(saltine_crackers); pour(milk); mix
- span: [80, 165]
  sha: b829d980c4
  plan: sprinkle(garlic_powder); sprinkle(onion_powder); sprinkle(salt); sprinkle(pepper); mix
- span: [169, 218]
  sha: d00bd40b92
  plan: grease
- span: [222, 265]
  sha: d742767c2a
  plan: scrape
- span: [269, 338]
  sha: 494bc33ce7
  plan: human; refrigerate(8h)
- span: [342, 392]
  sha: d0ab4fbf94
  plan: preheat(350F)
- span: [396, 471]
  sha: 855f957fde
  plan: human
- span: [475, 553]
  sha: aff02ff7d4
  plan: human
- span: [557, 596]
  sha: 7e7b6089f5
  plan: human
- span: [601, 657]
  sha: c721e37852
  plan: human
- span: [662, 721]
  sha: 965146b4fa
  plan: human
- span: [726, 760]
  sha: c4b2ebafec
  plan: human
- span: [765, 837]
  sha: 1b260a16d0
  plan: pour(water); pour(condensed_soup); pour(gravy_mix); mix
- span: [842, 873]
  sha: 7d63b97324
  plan: scrape
- span: [878, 920]
  sha: a6813bda62
  plan: human
- span: [925, 963]
  sha: 0d48555eb0
  plan: bake(1h)
- span: [968, 1027]
  sha: 4185d38673
  plan: human
