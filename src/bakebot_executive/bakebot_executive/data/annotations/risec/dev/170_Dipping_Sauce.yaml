risec: dev/170_Dipping_Sauce
title: Dipping Sauce
ingredients:
- mayonnaise
- ketchup
- horseradish
- paprika
- salt
- oregano
- black pepper
- cayenne pepper
sentences:
- span: [3, 117]
  sha: 6f91c4bb5d
  plan: pour(mayonnaise); pour(ketchup); pour(horseradish); pour(paprika); pour(salt); pour(oregano); pour(black_pepper);
    pour(cayenne_pepper); mix
- span: [121, 157]
  sha: 94c60a2c33
  plan: human; refrigerate
