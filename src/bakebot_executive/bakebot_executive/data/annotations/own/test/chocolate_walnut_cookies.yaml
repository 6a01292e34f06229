title: Chocolate Walnut Cookies
ingredients:
  - "1 cup walnuts"
  - "1/2 cup butter, softened"
  - "1/2 cup sugar"
  - "1/2 cup brown sugar"
  - "1 egg"
  - "1 1/4 cups flour"
  - "1/2 teaspoon baking soda"
  - "1 cup chocolate chips"
sentences:
  - {text: "Preheat the oven to 180°C.", plan: "preheat(180)"}
  - {text: "Coarsely chop the walnuts.", plan: "cut(walnuts)"}
  - {text: "Cream the butter with both sugars until fluffy.", plan: "pour(butter); pour(sugar); pour(brown_sugar); mix"}
  - {text: "Beat in the egg.", plan: "pour(eggs); mix"}
  - {text: "Mix in the flour and baking soda.", plan: "pour(flour); pour(baking_soda); mix"}
  - {text: "Fold in the chocolate chips and walnuts.", plan: "pour(chocolate_chips); pour(walnuts); mix"}
  - {text: "Place spoonfuls of the dough on a lined baking tray.", plan: "scrape"}
  - {text: "Bake for 12 minutes.", plan: "bake(12m)"}
