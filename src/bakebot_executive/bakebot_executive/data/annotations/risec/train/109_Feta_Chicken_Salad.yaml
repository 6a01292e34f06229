risec: train/109_Feta_Chicken_Salad
title: Feta Chicken Salad
ingredients:
- chicken
- celery
- red onion
- mayonnaise
- sour cream
- feta cheese
- dill
- salt
- pepper
sentences:
- span: [3, 70]
  sha: 162f750203
  plan: pour(chicken); pour(celery); pour(red_onion); mix
- span: [74, 158]
  sha: 80ab16279e
  plan: pour(mayonnaise); pour(sour_cream); pour(feta_cheese); pour(dill); mix
- span: [162, 211]
  sha: 47a2590710
  plan: mix
- span: [215, 264]
  sha: 003165650d
  plan: human; sprinkle(salt); sprinkle(pepper)
- span: [268, 316]
  sha: f4e5a75247
  plan: human; refrigerate
