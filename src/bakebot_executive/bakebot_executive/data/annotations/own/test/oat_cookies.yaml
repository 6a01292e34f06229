title: Chewy Oat Cookies
ingredients:
  - "3/4 cup butter"
  - "1 cup brown sugar"
  - "1 egg"
  - "1 teaspoon vanilla"
  - "1 cup flour"
  - "1 teaspoon baking soda"
  - "3 cups rolled oats"
sentences:
  - {text: "Preheat the oven to 350°F.", plan: "preheat(350F)"}
  - {text: "In a large bowl, cream the butter and brown sugar.", plan: "pour(butter); pour(brown_sugar); mix"}
  - {text: "Add the egg and vanilla and beat well.", plan: "pour(eggs); pour(vanilla_extract); mix"}
  - {text: "Stir in the flour and baking soda, then the oats.", plan: "pour(flour); pour(baking_soda); pour(rolled_oats); mix"}
  - {text: "Drop spoonfuls onto a greased baking sheet.", plan: "scrape"}
  - {text: "Bake for 10 to 12 minutes.", plan: "bake(10m)"}
  - {text: "Cool on a wire rack.", plan: "cool"}
