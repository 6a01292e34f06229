risec: train/077_Chicken_Tortellini_Soup_With_Zucchini_and_Tomatoes
title: Chicken Tortellini Soup With Zucchini and Tomatoes
ingredients:
- tortellini
- tomatoes
- zucchini
- basil
- parsley
- salt
- pepper
sentences:
- span: [3, 34]
  sha: 42eee0f558
  plan: human
- span: [38, 56]
  sha: ea2943b299
  plan: human
- span: [60, 205]
  sha: d6d2586ed4
  plan: pour(tortellini); pour(tomatoes); pour(zucchini); pour(basil)
- span: [209, 252]
  sha: 721c04ca14
  plan: human
- span: [256, 321]
  sha: 1ef5ebf4fb
  plan: pour(parsley); mix
- span: [325, 355]
  sha: 3b4910faba
  plan: pour(salt); pour(pepper)
