title: Pineapple Upside-Down Cake
ingredients:
  - "1 can pineapple rings"
  - "1/4 cup butter, melted"
  - "2/3 cup brown sugar"
  - "1 1/3 cups flour"
  - "2/3 cup sugar"
  - "1 1/2 teaspoons baking powder"
  - "1 egg"
  - "2/3 cup milk"
sentences:
  - {text: "Heat the oven to 350°F.", plan: "preheat(350F)"}
  - {text: "Drain the pineapple rings.", plan: "drain(pineapple_rings)"}
  - {text: "Pour the melted butter into the cake pan and sprinkle the brown sugar over it.", plan: "pour(butter); sprinkle(brown_sugar)"}
  - {text: "Arrange the pineapple rings on top.", plan: "pour(pineapple_rings)"}
  - {text: "Beat the flour, sugar, baking powder, egg and milk in a bowl until smooth.", plan: "pour(flour); pour(sugar); pour(baking_powder); pour(eggs); pour(milk); mix"}
  - {text: "Pour the batter over the pineapple.", plan: "scrape"}
  - {text: "Bake for 45 minutes.", plan: "bake(45m)"}
  - {text: "Let stand 5 minutes before turning out onto a plate.", plan: "wait(5m)"}
