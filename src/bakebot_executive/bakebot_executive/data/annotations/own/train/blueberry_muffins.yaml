title: Blueberry Muffins
ingredients:
  - "1 1/2 cups flour"
  - "3/4 cup sugar"
  - "1/2 teaspoon salt"
  - "2 teaspoons baking powder"
  - "1/3 cup vegetable oil"
  - "1 egg"
  - "1/3 cup milk"
  - "1 cup fresh blueberries"
sentences:
  - {text: "Preheat oven to 400 degrees F (200 degrees C).", plan: "preheat(400F)"}
  - {text: "Grease the muffin cups.", plan: "grease"}
  - {text: "Combine the flour, sugar, salt and baking powder.", plan: "pour(flour); pour(sugar); pour(salt); pour(baking_powder); mix"}
  - {text: "Add the vegetable oil, egg and milk.", plan: "pour(vegetable_oil); pour(eggs); pour(milk)"}
  - {text: "Mix until just moistened.", plan: "mix"}
  - {text: "Fold in the blueberries.", plan: "pour(blueberries); mix"}
  - {text: "Fill the muffin cups right to the top.", plan: "scrape"}
  - {text: "Bake for 20 to 25 minutes in the preheated oven.", plan: "bake(20m)"}
