title: Pumpkin Muffins
ingredients:
  - "1 3/4 cups flour"
  - "1 cup sugar"
  - "1 teaspoon baking soda"
  - "1 teaspoon cinnamon"
  - "1/2 teaspoon nutmeg"
  - "1 cup pumpkin puree"
  - "1/2 cup vegetable oil"
  - "2 eggs"
sentences:
  - {text: "Preheat oven to 350 F and line a muffin tin with paper cases.", plan: "preheat(350F); grease"}
  - {text: "Whisk together the dry ingredients in a bowl.", plan: "pour(flour); pour(sugar); pour(baking_soda); pour(cinnamon); pour(nutmeg); mix"}
  - {text: "Add the pumpkin puree, oil and eggs.", plan: "pour(pumpkin_puree); pour(vegetable_oil); pour(eggs)"}
  - {text: "Stir until smooth.", plan: "mix"}
  - {text: "Divide the batter among the muffin cups.", plan: "scrape"}
  - {text: "Bake for 22 minutes.", plan: "bake(22m)"}
  - {text: "Cool in the pan for 5 minutes.", plan: "cool(5m)"}
