risec: train/097_Chicken_Pot_Pie_II
title: Chicken Pot Pie II
ingredients:
- chicken
- chicken broth
- salt
- pepper
- milk
- butter
- onion
- celery
- flour
- vegetables
- parsley
- thyme
- pastry
- egg
sentences:
- span: [3, 103]
  sha: da1682ad24
  plan: pour(chicken); pour(chicken_broth); pour(salt); pour(pepper); mix
- span: [107, 146]
  sha: 1fe0062e62
  plan: human
- span: [150, 261]
  sha: 0c21d9ec37
  plan: human
- span: [265, 297]
  sha: 14bb35ae40
  plan: human; cool
- span: [301, 363]
  sha: b71c2691f8
  plan: human
- span: [367, 392]
  sha: 546fb3ff72
  plan: human
- span: [396, 453]
  sha: c5f99baf7d
  plan: pour(milk)
- span: [457, 490]
  sha: 64129db7f9
  plan: human
- span: [494, 553]
  sha: 4d6145afd9
  plan: human
- span: [558, 583]
  sha: a4e189ef39
  plan: pour(onion); pour(celery)
- span: [588, 619]
  sha: fb95d22480
  plan: human; mix
- span: [624, 657]
  sha: e6e984e4f1
  plan: pour(flour); mix
- span: [662, 694]
  sha: d7acc5cec9
  plan: mix
- span: [699, 763]
  sha: 24223b213e
  plan: human; mix
- span: [768, 815]
  sha: d2b6b9a031
  plan: pour(vegetables); pour(parsley); pour(thyme)
- span: [820, 872]
  sha: 9e7dcfe86f
  plan: scrape
- span: [877, 923]
  sha: 7fed6355d5
  plan: preheat(400F)
- span: [928, 1027]
  sha: 1a3cc8c485
  plan: human
- span: [1032, 1072]
  sha: 2bf2549320
  plan: human
- span: [1077, 1110]
  sha: 7ab0e89b44
  plan: pour(pastry)
- span: [1115, 1186]
  sha: ef4049ca8e
  plan: human
- span: [1191, 1329]
  sha: d15a39130b
  plan: human; bake(30m)
- span: [1334, 1368]
  sha: 4da670ea66
  plan: cool(10m); human
