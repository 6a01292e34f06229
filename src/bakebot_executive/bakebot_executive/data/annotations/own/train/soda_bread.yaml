title: Irish Soda Bread
ingredients:
  - "4 cups flour"
  - "1 teaspoon baking soda"
  - "1 teaspoon salt"
  - "1 3/4 cups buttermilk"
sentences:
  - {text: "Preheat oven to 425°F and lightly grease a baking sheet.", plan: "preheat(425F); grease"}
  - {text: "Mix the flour, baking soda and salt in a large bowl.", plan: "pour(flour); pour(baking_soda); pour(salt); mix"}
  - {text: "Pour in the buttermilk and stir to a sticky dough.", plan: "pour(buttermilk); mix"}
  - {text: "Shape into a round loaf and place on the sheet.", plan: "human; scrape"}
  - {text: "Cut a deep cross on top.", plan: "human"}
  - {text: "Bake 35 to 40 minutes.", plan: "bake(35m)"}
