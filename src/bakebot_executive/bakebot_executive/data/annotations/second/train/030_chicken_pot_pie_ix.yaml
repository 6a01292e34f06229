risec: train/030_chicken_pot_pie_ix
title: chicken pot pie ix
ingredients:
- chicken
- carrots
- peas
- celery
- onions
- butter
- flour
- salt
- pepper
- celery seed
- chicken broth
- milk
- pie crust
sentences:
- span: [3, 49]
  sha: d069b95993
  plan: preheat(425F)
- span: [53, 111]
  sha: 1c25333481
  plan: pour(chicken); pour(carrots); pour(peas); pour(celery); mix
- span: [115, 158]
  sha: e6fee5a530
  plan: human
- span: [162, 200]
  sha: 903711e890
  plan: human; place(mixing_bowl)
- span: [204, 287]
  sha: c105594bd9
  plan: human
- span: [291, 336]
  sha: '7782458879'
  plan: pour(flour); pour(salt); pour(pepper); pour(celery_seed); mix
- span: [340, 378]
  sha: 529f830657
  plan: pour(chicken_broth); pour(milk); mix
- span: [382, 422]
  sha: 3f761f7d03
  plan: human
- span: [426, 457]
  sha: 2dcddbf5f4
  plan: human
- span: [462, 508]
  sha: 3f2735e7c9
  plan: scrape
- span: [513, 542]
  sha: 71b484ac09
  plan: ''
  reason: adds nothing
- span: [547, 607]
  sha: ea2c161206
  plan: human
- span: [612, 673]
  sha: acc29d0dbb
  plan: human
- span: [678, 781]
  sha: 019114368a
  plan: bake(30m)
- span: [786, 821]
  sha: 6349c21cdd
  plan: cool(10m)
