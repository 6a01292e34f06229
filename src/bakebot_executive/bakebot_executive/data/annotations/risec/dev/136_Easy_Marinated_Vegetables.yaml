risec: dev/136_Easy_Marinated_Vegetables
title: Easy Marinated Vegetables
ingredients:
- broccoli
- cauliflower
- bell pepper
- cucumber
- carrot
- italian salad dressing
sentences:
- span: [3, 45]
  sha: 06636b7f1a
  plan: human
- span: [49, 130]
  sha: 0373bdebe2
  plan: human
- span: [134, 158]
  sha: 7dd099a48e
  plan: drain(broccoli); drain(cauliflower)
- span: [162, 279]
  sha: 341ecb5292
  plan: pour(broccoli); pour(cauliflower); pour(bell_pepper); pour(cucumber); pour(carrot); pour(italian_salad_dressing);
    mix
- span: [283, 342]
  sha: c6064eb29b
  plan: human; refrigerate(1h)
