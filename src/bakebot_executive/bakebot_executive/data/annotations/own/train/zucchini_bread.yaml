title: Zucchini Bread
ingredients:
  - "2 zucchini"
  - "3 eggs"
  - "1 cup vegetable oil"
  - "2 cups sugar"
  - "3 cups flour"
  - "1 teaspoon baking soda"
  - "1 teaspoon salt"
  - "1 tablespoon cinnamon"
sentences:
  - {text: "Grease and flour two loaf pans.", plan: "grease"}
  - {text: "Preheat oven to 325 degrees F.", plan: "preheat(325F)"}
  - {text: "Cut the zucchini into chunks.", plan: "cut(zucchini)"}
  - {text: "Beat the eggs, oil and sugar in a large bowl.", plan: "pour(eggs); pour(vegetable_oil); pour(sugar); mix"}
  - {text: "Stir in the zucchini.", plan: "pour(zucchini); mix"}
  - {text: "Add the remaining ingredients and mix well.", plan: "pour(flour); pour(baking_soda); pour(salt); pour(cinnamon); mix"}
  - {text: "Pour the batter into the prepared pans.", plan: "scrape"}
  - {text: "Bake for 60 minutes.", plan: "bake(60m)"}
  - {text: "Cool in the pans on a rack for 20 minutes.", plan: "cool(20m)"}
