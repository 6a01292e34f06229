title: Banana Bread
ingredients:
  - "3 ripe bananas, mashed"
  - "1/3 cup melted butter"
  - "1 teaspoon baking soda"
  - "1 pinch salt"
  - "3/4 cup sugar"
  - "1 large egg, beaten"
  - "1 teaspoon vanilla extract"
  - "1 1/2 cups all-purpose flour"
sentences:
  - {text: "Preheat the oven to 350°F and butter a loaf pan.", plan: "preheat(350F); grease"}
  - {text: "In a mixing bowl, stir the melted butter into the mashed bananas.", plan: "pour(butter); pour(bananas); mix"}
  - {text: "Mix in the baking soda and salt.", plan: "pour(baking_soda); pour(salt); mix"}
  - {text: "Stir in the sugar, beaten egg, and vanilla extract.", plan: "pour(sugar); pour(eggs); pour(vanilla_extract); mix"}
  - {text: "Mix in the flour.", plan: "pour(flour); mix"}
  - {text: "Pour the batter into the prepared loaf pan.", plan: "scrape"}
  - {text: "Bake for 1 hour, until a tester comes out clean.", plan: "bake(1h)"}
  - {text: "Remove from the oven and let cool completely.", plan: "cool"}
