title: Apple Cinnamon Cake
ingredients:
  - "3 apples"
  - "2 cups flour"
  - "1 cup sugar"
  - "2 teaspoons baking powder"
  - "2 teaspoons cinnamon"
  - "2 eggs"
  - "1/2 cup vegetable oil"
  - "1/2 cup milk"
sentences:
  - {text: "Preheat the oven to 175°C.", plan: "preheat(175)"}
  - {text: "Grease a 9 inch round cake pan.", plan: "grease"}
  - {text: "Peel and core the apples, then slice them.", plan: "peel(apples); core(apples); slice(apples)"}
  - {text: "Whisk the flour, sugar, baking powder and cinnamon together in a bowl.", plan: "pour(flour); pour(sugar); pour(baking_powder); pour(cinnamon); mix"}
  - {text: "Add the eggs, oil and milk and beat until smooth.", plan: "pour(eggs); pour(vegetable_oil); pour(milk); mix"}
  - {text: "Stir in the apples.", plan: "pour(apples); mix"}
  - {text: "Pour the batter into the pan.", plan: "scrape"}
  - {text: "Bake for 40 minutes.", plan: "bake(40m)"}
  - {text: "Serve with whipped cream.", plan: "human"}
