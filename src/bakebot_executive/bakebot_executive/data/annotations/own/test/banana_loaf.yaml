title: Banana Walnut Loaf
ingredients:
  - "2 bananas"
  - "1/2 cup walnuts"
  - "1/2 cup butter, softened"
  - "3/4 cup brown sugar"
  - "2 eggs"
  - "1 3/4 cups flour"
  - "1 teaspoon baking soda"
sentences:
  - {text: "Heat the oven to 350°F and grease a loaf pan.", plan: "preheat(350F); grease"}
  - {text: "Slice the bananas and chop the walnuts.", plan: "slice(bananas); cut(walnuts)"}
  - {text: "Cream the butter and brown sugar in a large bowl.", plan: "pour(butter); pour(brown_sugar); mix"}
  - {text: "Beat in the eggs and the bananas.", plan: "pour(eggs); pour(bananas); mix"}
  - {text: "Stir in the flour and baking soda.", plan: "pour(flour); pour(baking_soda); mix"}
  - {text: "Fold in the walnuts.", plan: "pour(walnuts); mix"}
  - {text: "Pour the batter into the loaf pan.", plan: "scrape"}
  - {text: "Bake for 1 hour.", plan: "bake(1h)"}
  - {text: "Cool for 10 minutes before slicing.", plan: "cool(10m)"}
