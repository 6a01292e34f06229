risec: dev/166_Campagnard_Sauce
title: Campagnard Sauce
ingredients:
- garlic
- goat cheese
- celery
- balsamic vinegar
- olive oil
- salt
- pepper
sentences:
- span: [3, 89]
  sha: 8bc8c9f6cf
  plan: pour(garlic); pour(goat_cheese); pour(celery); pour(balsamic_vinegar); pour(olive_oil); mix
- span: [93, 130]
  sha: 556074c602
  plan: sprinkle(salt); sprinkle(pepper)
- span: [134, 171]
  sha: bf9f0ac58f
  plan: mix
- span: [175, 198]
  sha: 984c340aa9
  plan: human; refrigerate
- span: [202, 216]
  sha: a74db555e9
  plan: human
