title: Honey Bran Muffins
ingredients:
  - "1 1/2 cups wheat bran"
  - "1 cup milk"
  - "1/3 cup vegetable oil"
  - "1 egg"
  - "1/3 cup honey"
  - "1 cup flour"
  - "1 teaspoon baking soda"
  - "1/2 teaspoon salt"
sentences:
  - {text: "Preheat oven to 190°C and grease a muffin tin.", plan: "preheat(190); grease"}
  - {text: "Mix the wheat bran and milk, and let stand for 10 minutes.", plan: "pour(wheat_bran); pour(milk); mix; wait(10m)"}
  - {text: "Beat in the oil, egg and honey.", plan: "pour(vegetable_oil); pour(eggs); pour(honey); mix"}
  - {text: "Add the flour, baking soda and salt and stir just until moistened.", plan: "pour(flour); pour(baking_soda); pour(salt); mix"}
  - {text: "Fill the muffin cups.", plan: "scrape"}
  - {text: "Bake 15 to 20 minutes.", plan: "bake(15m)"}
