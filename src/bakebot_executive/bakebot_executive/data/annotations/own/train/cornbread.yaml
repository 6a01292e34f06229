title: Cornbread
ingredients:
  - "1 cup cornmeal"
  - "1 cup flour"
  - "1/4 cup sugar"
  - "1 tablespoon baking powder"
  - "1/2 teaspoon salt"
  - "1 cup milk"
  - "1/3 cup vegetable oil"
  - "1 egg"
sentences:
  - {text: "Preheat oven to 400°F.", plan: "preheat(400F)"}
  - {text: "Grease an 8-inch baking pan.", plan: "grease"}
  - {text: "In a large bowl, combine cornmeal, flour, sugar, baking powder and salt.", plan: "pour(cornmeal); pour(flour); pour(sugar); pour(baking_powder); pour(salt); mix"}
  - {text: "Add milk, oil and egg, stirring just until the dry ingredients are moistened.", plan: "pour(milk); pour(vegetable_oil); pour(eggs); mix"}
  - {text: "Pour the batter into the pan.", plan: "scrape"}
  - {text: "Bake 20 to 25 minutes or until golden brown.", plan: "bake(20m)"}
  - {text: "Serve warm.", plan: "human"}
