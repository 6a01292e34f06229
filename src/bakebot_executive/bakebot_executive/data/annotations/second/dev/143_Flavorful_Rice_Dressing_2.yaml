risec: dev/143_Flavorful_Rice_Dressing_2
title: Flavorful Rice Dressing 2
ingredients:
- bread
- water
- celery
- onion
- mushrooms
- oil
sentences:
- span: [3, 49]
  sha: d171dbf8b2
  plan: pour(bread); pour(water); mix
- span: [53, 142]
  sha: 7641f71c91
  plan: human; mix
- span: [146, 170]
  sha: e49e4211e2
  plan: pour(celery); pour(onion); pour(mushrooms); pour(oil); mix
- span: [174, 210]
  sha: 7484dec784
  plan: mix
- span: [214, 248]
  sha: 5cc392203b
  plan: scrape
- span: [252, 299]
  sha: 15131431c4
  plan: human; bake(30m, 350F)
