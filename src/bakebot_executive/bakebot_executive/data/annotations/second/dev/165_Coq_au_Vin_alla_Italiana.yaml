risec: dev/165_Coq_au_Vin_alla_Italiana
title: Coq au Vin alla Italiana
ingredients:
- oil
- garlic
- flour
- poultry seasoning
- chicken
- sausage
- onion
- carrots
- mushrooms
- rosemary
- wine
- tomatoes
- salt
- pepper
sentences:
- span: [3, 32]
  sha: '5627017563'
  plan: human
- span: [36, 58]
  sha: c6763f3621
  plan: pour(garlic)
- span: [62, 98]
  sha: 04dec3226f
  plan: sprinkle(poultry_seasoning)
- span: [102, 178]
  sha: 748ba16f74
  plan: human
- span: [182, 227]
  sha: 01a0ea93ba
  plan: pour(sausage); human
- span: [231, 300]
  sha: f5d94a377c
  plan: pour(onion); pour(carrots); pour(mushrooms); pour(rosemary)
- span: [304, 322]
  sha: 5e118d9f3c
  plan: mix
- span: [326, 358]
  sha: c78b2088eb
  plan: pour(wine); pour(tomatoes); mix
- span: [362, 412]
  sha: 2ee2dea636
  plan: human
- span: [417, 492]
  sha: 7003d73c0c
  plan: sprinkle(salt); sprinkle(pepper); human
- span: [497, 541]
  sha: afcf91ad37
  plan: cool(10m); human
