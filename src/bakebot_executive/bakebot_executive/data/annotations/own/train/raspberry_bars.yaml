title: Raspberry Oat Bars
ingredients:
  - "1 1/2 cups flour"
  - "1 1/2 cups rolled oats"
  - "1 cup brown sugar"
  - "1 teaspoon baking soda"
  - "3/4 cup butter, melted"
  - "1 cup raspberries"
sentences:
  - {text: "Preheat the oven to 375°F and grease a 9-inch pan.", plan: "preheat(375F); grease"}
  - {text: "Combine all ingredients except the raspberries in a bowl.", plan: "pour(flour); pour(rolled_oats); pour(brown_sugar); pour(baking_soda); pour(butter); mix"}
  - {text: "Press most of the mixture into the pan.", plan: "scrape"}
  - {text: "Scatter the raspberries on top.", plan: "sprinkle(raspberries)"}
  - {text: "Bake 30 minutes.", plan: "bake(30m)"}
  - {text: "Refrigerate until set, then cut into bars.", plan: "refrigerate; human"}
