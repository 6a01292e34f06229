title: Honey Cake
ingredients:
  - "1 cup honey"
  - "1/2 cup vegetable oil"
  - "3 eggs"
  - "1 cup sugar"
  - "2 1/2 cups flour"
  - "2 teaspoons baking powder"
  - "1 teaspoon cinnamon"
  - "1 cup orange juice"
sentences:
  - {text: "Preheat the oven to 180 degrees C.", plan: "preheat(180)"}
  - {text: "Grease a tube pan.", plan: "grease"}
  - {text: "Whisk the honey, oil, eggs and sugar until blended.", plan: "pour(honey); pour(vegetable_oil); pour(eggs); pour(sugar); mix"}
  - {text: "Gradually add the flour, baking powder and cinnamon alternately with the orange juice, mixing well.", plan: "pour(flour); pour(baking_powder); pour(cinnamon); pour(orange_juice); mix"}
  - {text: "Pour the batter into the pan.", plan: "scrape"}
  - {text: "Bake 55 minutes.", plan: "bake(55m)"}
  - {text: "Allow to cool in the pan for 15 minutes.", plan: "cool(15m)"}
