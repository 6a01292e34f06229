risec: train/066_Crab_Cake_Sauce
title: Crab Cake Sauce
ingredients:
- sour cream
- mayonnaise
- cottage cheese
- salsa
- cayenne pepper
- lemon juice
- yogurt
sentences:
- span: [3, 137]
  sha: 1363fd1619
  plan: pour(sour_cream); pour(mayonnaise); pour(cottage_cheese); pour(salsa); pour(cayenne_pepper); pour(lemon_juice);
    pour(yogurt); mix; mix
- span: [141, 162]
  sha: a00eba6021
  plan: refrigerate
