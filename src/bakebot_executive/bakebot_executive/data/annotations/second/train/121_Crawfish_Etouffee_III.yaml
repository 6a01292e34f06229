risec: train/121_Crawfish_Etouffee_III
title: Crawfish Etouffee III
ingredients:
- onion
- tomato soup
- mushroom soup
- tomatoes
- crawfish
sentences:
- span: [3, 63]
  sha: 58cb7321ab
  plan: human
- span: [67, 119]
  sha: 72d1b97cfc
  plan: pour(tomato_soup); pour(mushroom_soup); pour(tomatoes)
- span: [123, 145]
  sha: 05f5f54c4b
  plan: human
- span: [149, 207]
  sha: 673867ca70
  plan: pour(crawfish); human
