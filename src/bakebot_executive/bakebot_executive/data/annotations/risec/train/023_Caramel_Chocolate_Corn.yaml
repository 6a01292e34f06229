risec: train/023_Caramel_Chocolate_Corn
title: Caramel Chocolate Corn
ingredients:
- popcorn
- peanuts
- sugar
- butter
- corn syrup
- vanilla
- salt
- baking soda
- chocolate
- shortening
sentences:
- span: [3, 24]
  sha: ca9db52a82
  plan: grease
- span: [28, 69]
  sha: 9a36034fbe
  plan: pour(popcorn); pour(peanuts)
- span: [73, 83]
  sha: 7c7766b6ff
  plan: place(mixing_bowl)
- span: [87, 165]
  sha: fe6629eb05
  plan: pour(sugar); pour(butter); pour(corn_syrup); pour(vanilla); pour(salt); mix
- span: [169, 203]
  sha: cc93a08ca8
  plan: human
- span: [207, 227]
  sha: 1de88ddec0
  plan: pour(baking_soda); mix
- span: [231, 279]
  sha: 805b5922c5
  plan: mix
- span: [283, 333]
  sha: 4820a11012
  plan: human
- span: [337, 384]
  sha: d6c81f9a24
  plan: human; mix
- span: [389, 433]
  sha: fa5fd693ea
  plan: scrape; cool
- span: [438, 497]
  sha: 89435ffdcf
  plan: pour(chocolate); pour(shortening); mix
- span: [502, 552]
  sha: ff0eb3da90
  plan: human; mix
- span: [557, 586]
  sha: a8f383f9ab
  plan: scrape
- span: [591, 615]
  sha: 232fa02ad9
  plan: cool
