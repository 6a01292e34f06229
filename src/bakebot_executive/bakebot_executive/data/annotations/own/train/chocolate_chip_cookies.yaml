title: Classic Chocolate Chip Cookies
ingredients:
  - "1 cup butter, softened"
  - "3/4 cup white sugar"
  - "3/4 cup packed brown sugar"
  - "2 eggs"
  - "1 teaspoon vanilla extract"
  - "2 1/4 cups all-purpose flour"
  - "1 teaspoon baking soda"
  - "1/2 teaspoon salt"
  - "2 cups semisweet chocolate chips"
sentences:
  - {text: "Preheat the oven to 375 degrees F.", plan: "preheat(375F)"}
  - {text: "In a large bowl, cream together the butter, white sugar and brown sugar until smooth.", plan: "pour(butter); pour(sugar); pour(brown_sugar); mix"}
  - {text: "Beat in the eggs one at a time, then stir in the vanilla.", plan: "pour(eggs); mix; pour(vanilla_extract); mix"}
  - {text: "Add the flour, baking soda and salt.", plan: "pour(flour); pour(baking_soda); pour(salt)"}
  - {text: "Stir in the chocolate chips.", plan: "pour(chocolate_chips); mix"}
  - {text: "Drop by rounded spoonfuls onto ungreased cookie sheets.", plan: "scrape"}
  - {text: "Bake for 10 minutes in the preheated oven.", plan: "bake(10m)"}
  - {text: "Cool on wire racks.", plan: "cool"}
