risec: train/025_Cheddar_Artichoke_Quiche_Cups
title: Cheddar Artichoke Quiche Cups
ingredients:
- artichokes
- onion
- garlic
- egg
- bread crumbs
- mustard
- oregano
- pepper
- hot pepper sauce
- cheese
- parsley
sentences:
- span: [3, 52]
  sha: 194cef960a
  plan: drain(artichokes)
- span: [56, 83]
  sha: c60fd31e0d
  plan: cut(artichokes)
- span: [87, 169]
  sha: ff4d665584
  plan: human
- span: [173, 267]
  sha: 26cf0fd3a5
  plan: pour(egg); pour(bread_crumbs); pour(mustard); pour(oregano); pour(pepper); pour(hot_pepper_sauce); mix
- span: [271, 338]
  sha: 80cee7f13f
  plan: pour(cheese); pour(parsley); pour(artichokes); mix
- span: [342, 388]
  sha: ff2b507b03
  plan: scrape
- span: [392, 445]
  sha: eed7998b59
  plan: bake(15m, 325F)
- span: [449, 507]
  sha: 6ee5b76c6f
  plan: cool(5m)
- span: [511, 522]
  sha: 8c35330fcf
  plan: human
