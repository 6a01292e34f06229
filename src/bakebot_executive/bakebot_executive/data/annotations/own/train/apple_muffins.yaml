title: Diced Apple Muffins
ingredients:
  - "2 apples"
  - "2 cups flour"
  - "3/4 cup sugar"
  - "2 teaspoons baking powder"
  - "1 teaspoon cinnamon"
  - "1 egg"
  - "1 cup milk"
  - "1/3 cup vegetable oil"
sentences:
  - {text: "Preheat the oven to 400°F.", plan: "preheat(400F)"}
  - {text: "Peel the apples and dice them.", plan: "peel(apples); slice(apples); julienne(apples); dice(apples)"}
  - {text: "Combine the flour, sugar, baking powder and cinnamon.", plan: "pour(flour); pour(sugar); pour(baking_powder); pour(cinnamon); mix"}
  - {text: "Add the egg, milk and oil and stir until just moist.", plan: "pour(eggs); pour(milk); pour(vegetable_oil); mix"}
  - {text: "Fold in the apples.", plan: "pour(apples); mix"}
  - {text: "Fill greased muffin cups two-thirds full.", plan: "scrape"}
  - {text: "Bake for 20 minutes.", plan: "bake(20m)"}
