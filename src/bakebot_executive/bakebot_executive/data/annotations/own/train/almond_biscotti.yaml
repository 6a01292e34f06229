title: Almond Biscotti
ingredients:
  - "1 cup almonds"
  - "3/4 cup sugar"
  - "2 eggs"
  - "1 teaspoon almond extract"
  - "2 cups flour"
  - "1 teaspoon baking powder"
  - "1/4 teaspoon salt"
sentences:
  - {text: "Preheat oven to 350°F and line a baking sheet.", plan: "preheat(350F); grease"}
  - {text: "Chop the almonds coarsely.", plan: "cut(almonds)"}
  - {text: "Beat the sugar, eggs and almond extract in a bowl.", plan: "pour(sugar); pour(eggs); pour(almond_extract); mix"}
  - {text: "Add the flour, baking powder and salt, then the almonds, and mix to a dough.", plan: "pour(flour); pour(baking_powder); pour(salt); pour(almonds); mix"}
  - {text: "Form the dough into a log on the baking sheet.", plan: "scrape"}
  - {text: "Bake 25 minutes.", plan: "bake(25m)"}
  - {text: "Cool for 10 minutes, then cut into slices.", plan: "cool(10m); human"}
  - {text: "Bake the slices for another 10 minutes.", plan: "bake(10m)"}
