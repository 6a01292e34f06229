title: Strawberry Muffins
ingredients:
  - "1 cup strawberries"
  - "2 cups flour"
  - "1/2 cup sugar"
  - "1 tablespoon baking powder"
  - "1/2 teaspoon salt"
  - "1 egg"
  - "3/4 cup milk"
  - "1/3 cup vegetable oil"
sentences:
  - {text: "Preheat the oven to 400°F and line a muffin pan.", plan: "preheat(400F); grease"}
  - {text: "Quarter the strawberries.", plan: "halve(strawberries); quarter(strawberries)"}
  - {text: "Stir together the flour, sugar, baking powder and salt.", plan: "pour(flour); pour(sugar); pour(baking_powder); pour(salt); mix"}
  - {text: "Add the egg, milk and oil; stir just until combined.", plan: "pour(eggs); pour(milk); pour(vegetable_oil); mix"}
  - {text: "Gently fold in the strawberries.", plan: "pour(strawberries); mix"}
  - {text: "Divide the batter among the cups.", plan: "scrape"}
  - {text: "Bake for 20 minutes.", plan: "bake(20m)"}
