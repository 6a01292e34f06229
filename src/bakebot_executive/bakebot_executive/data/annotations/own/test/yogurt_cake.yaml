title: Yogurt Cake
ingredients:
  - "1 cup plain yogurt"
  - "1 cup sugar"
  - "3 eggs"
  - "1/2 cup vegetable oil"
  - "1 teaspoon vanilla extract"
  - "1 1/2 cups flour"
  - "2 teaspoons baking powder"
sentences:
  - {text: "Heat the oven to 180°C.", plan: "preheat(180)"}
  - {text: "Butter a round cake tin.", plan: "grease"}
  - {text: "Whisk the yogurt, sugar and eggs in a large bowl.", plan: "pour(yogurt); pour(sugar); pour(eggs); mix"}
  - {text: "Add the oil and vanilla extract.", plan: "pour(vegetable_oil); pour(vanilla_extract)"}
  - {text: "Sift in the flour and baking powder and mix until smooth.", plan: "pour(flour); pour(baking_powder); mix"}
  - {text: "Pour into the tin.", plan: "scrape"}
  - {text: "Bake for 35 minutes.", plan: "bake(35m)"}
  - {text: "Leave to cool for 15 minutes.", plan: "cool(15m)"}
