risec: dev/154_Chicken_Spinach_Bake
title: Chicken Spinach Bake
ingredients:
- parmesan cheese
- butter
- spinach
- eggs
- onion salt
- nutmeg
- bread crumbs
- chicken
- salt
- pepper
- flour
- milk
- cheese
- mushrooms
sentences:
- span: [3, 42]
  sha: 53385590f3
  plan: ''
  reason: ingredient
- span: [46, 88]
  sha: 68b28ff917
  plan: ''
  reason: ingredient
- span: [92, 143]
  sha: f124236775
  plan: drain(spinach); human
- span: [147, 180]
  sha: e69439fe26
  plan: pour(eggs); pour(onion_salt); pour(nutmeg); mix
- span: [184, 234]
  sha: 5b2ded49aa
  plan: pour(spinach); pour(parmesan_cheese); mix
- span: [238, 282]
  sha: 1dd2389107
  plan: pour(bread_crumbs); mix
- span: [286, 349]
  sha: 5794866dda
  plan: sprinkle(salt); sprinkle(pepper); human
- span: [353, 392]
  sha: a5175e3e07
  plan: pour(chicken)
- span: [396, 450]
  sha: 97a697218a
  plan: scrape
- span: [455, 514]
  sha: 310fc52f72
  plan: sprinkle(butter)
- span: [519, 593]
  sha: 1cefe6bda6
  plan: bake(35m, 350F)
- span: [598, 660]
  sha: c110782927
  plan: human; pour(flour); mix
- span: [665, 693]
  sha: caca271f91
  plan: mix
- span: [698, 749]
  sha: af227bfc7e
  plan: pour(milk); human; mix
- span: [754, 787]
  sha: 762ed57263
  plan: pour(cheese); mix
- span: [792, 828]
  sha: 5db03c8e62
  plan: human
- span: [833, 858]
  sha: a8fd7ecf6f
  plan: pour(mushrooms); mix
- span: [863, 935]
  sha: c22a91f100
  plan: human
