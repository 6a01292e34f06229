risec: train/124_Garden_Potato_Salad
title: Garden Potato Salad
ingredients:
- potatoes
- eggs
- celery
- green onions
- radishes
- salt
- pepper
- vinegar
- sugar
- dry mustard
- mayonnaise
sentences:
- span: [3, 103]
  sha: 431cb21f3f
  plan: pour(potatoes); pour(eggs); pour(celery); pour(green_onions); pour(radishes); pour(salt); pour(pepper);
    mix; place(mixing_bowl)
- span: [107, 186]
  sha: c783ea5c54
  plan: pour(vinegar); pour(sugar); pour(dry_mustard); mix
- span: [190, 237]
  sha: 0713c29e22
  plan: human; mix
- span: [241, 246]
  sha: 590e9784ea
  plan: cool
- span: [250, 279]
  sha: 62fc3e9f9d
  plan: pour(mayonnaise); mix; mix
- span: [283, 322]
  sha: adc2729a18
  plan: mix
- span: [326, 356]
  sha: 34c1190bb5
  plan: refrigerate
