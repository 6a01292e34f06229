risec: train/027_Baked_Spaghetti_Squash_Lasagna_Style
title: Baked Spaghetti Squash Lasagna Style
ingredients:
- squash
- onion
- garlic
- tomatoes
- basil
- bouillon cube
- black pepper
- olives
- mozzarella cheese
- parmesan cheese
sentences:
- span: [3, 49]
  sha: de8174c912
  plan: preheat(325F)
- span: [53, 109]
  sha: 27b63523cc
  plan: grease
- span: [113, 167]
  sha: bcb63003bc
  plan: pour(squash)
- span: [171, 257]
  sha: 3a57b83e42
  plan: bake(35m)
- span: [261, 288]
  sha: 665823cc41
  plan: cool
- span: [292, 349]
  sha: 7ac45581e8
  plan: human
- span: [353, 417]
  sha: e811e67586
  plan: human
- span: [421, 478]
  sha: 88e9837def
  plan: pour(tomatoes); pour(basil); pour(bouillon_cube); pour(black_pepper); mix
- span: [482, 548]
  sha: b82ff17987
  plan: human
- span: [553, 609]
  sha: 3b29bff99a
  plan: human
- span: [614, 727]
  sha: a93e150d8b
  plan: human
- span: [732, 810]
  sha: c48fda31d6
  plan: human
- span: [815, 840]
  sha: 41e7e1b0bc
  plan: sprinkle(parmesan_cheese)
- span: [845, 919]
  sha: d46c0daef4
  plan: bake(20m)
