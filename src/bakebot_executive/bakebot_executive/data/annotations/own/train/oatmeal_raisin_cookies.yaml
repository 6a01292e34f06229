title: Oatmeal Raisin Cookies
ingredients:
  - "1/2 cup butter, softened"
  - "2/3 cup brown sugar"
  - "1 egg"
  - "1/2 teaspoon vanilla"
  - "3/4 cup flour"
  - "1/2 teaspoon baking soda"
  - "1/2 teaspoon cinnamon"
  - "1 1/2 cups rolled oats"
  - "3/4 cup raisins"
sentences:
  - {text: "Heat oven to 350 degrees.", plan: "preheat(350F)"}
  - {text: "Beat butter and brown sugar until creamy.", plan: "pour(butter); pour(brown_sugar); mix"}
  - {text: "Add egg and vanilla; beat well.", plan: "pour(eggs); pour(vanilla_extract); mix"}
  - {text: "Add the combined flour, baking soda and cinnamon; mix well.", plan: "pour(flour); pour(baking_soda); pour(cinnamon); mix"}
  - {text: "Stir in oats and raisins.", plan: "pour(rolled_oats); pour(raisins); mix"}
  - {text: "Drop dough by rounded tablespoonfuls onto an ungreased cookie sheet.", plan: "scrape"}
  - {text: "Bake 10 to 12 minutes or until light golden brown.", plan: "bake(10m)"}
  - {text: "Cool 1 minute on the cookie sheet.", plan: "cool(1m)"}
  - {text: "Store tightly covered.", plan: "human"}
