title: Snickerdoodles
ingredients:
  - "1/2 cup butter, softened"
  - "1 cup sugar"
  - "1 egg"
  - "1 1/2 cups flour"
  - "1 teaspoon baking soda"
  - "1/4 teaspoon salt"
  - "2 teaspoons cinnamon"
sentences:
  - {text: "Heat the oven to 400°F.", plan: "preheat(400F)"}
  - {text: "Mix the butter, sugar and egg thoroughly.", plan: "pour(butter); pour(sugar); pour(eggs); mix"}
  - {text: "Blend in the flour, baking soda and salt.", plan: "pour(flour); pour(baking_soda); pour(salt); mix"}
  - {text: "Shape the dough into balls and arrange on an ungreased baking sheet.", plan: "human; scrape"}
  - {text: "Sprinkle with cinnamon.", plan: "sprinkle(cinnamon)"}
  - {text: "Bake 8 to 10 minutes.", plan: "bake(8m)"}
  - {text: "Immediately remove to a wire rack to cool.", plan: "human; cool"}
