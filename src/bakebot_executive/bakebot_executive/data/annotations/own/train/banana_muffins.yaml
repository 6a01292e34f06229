title: Banana Oat Muffins
ingredients:
  - "2 bananas"
  - "1 cup rolled oats"
  - "1 cup flour"
  - "1/2 cup brown sugar"
  - "1 teaspoon baking soda"
  - "1 egg"
  - "1/2 cup milk"
  - "1/4 cup vegetable oil"
sentences:
  - {text: "Preheat oven to 375 degrees.", plan: "preheat(375F)"}
  - {text: "Grease a 12-cup muffin pan.", plan: "grease"}
  - {text: "Slice the bananas.", plan: "slice(bananas)"}
  - {text: "Combine the bananas, egg, milk and oil in a bowl and mix well.", plan: "pour(bananas); pour(eggs); pour(milk); pour(vegetable_oil); mix; mix"}
  - {text: "Add the oats, flour, brown sugar and baking soda.", plan: "pour(rolled_oats); pour(flour); pour(brown_sugar); pour(baking_soda)"}
  - {text: "Stir just until combined.", plan: "mix"}
  - {text: "Spoon the batter into the muffin cups.", plan: "scrape"}
  - {text: "Bake 18 to 20 minutes.", plan: "bake(18m)"}
