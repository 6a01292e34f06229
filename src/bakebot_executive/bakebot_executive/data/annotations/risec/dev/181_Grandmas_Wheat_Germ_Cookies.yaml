risec: dev/181_Grandmas_Wheat_Germ_Cookies
title: Grandmas Wheat Germ Cookies
ingredients:
- flour
- wheat germ
- applesauce
- oil
- eggs
- chocolate chip
- walnuts
sentences:
- span: [3, 61]
  sha: d8eaae1eec
  plan: pour(flour); pour(wheat_germ); mix
- span: [65, 102]
  sha: 694b913452
  plan: pour(applesauce); pour(oil); pour(eggs); mix
- span: [106, 141]
  sha: d3c7296d62
  plan: mix
- span: [145, 184]
  sha: 9b548821a9
  plan: pour(chocolate_chip); pour(walnuts); mix
- span: [188, 282]
  sha: ca281cadee
  plan: scrape
- span: [286, 358]
  sha: 25acda7d35
  plan: human
- span: [362, 457]
  sha: 5ab12e538d
  plan: bake(10m, 350F)
- span: [461, 509]
  sha: cf8e80fd7e
  plan: cool(1m)
