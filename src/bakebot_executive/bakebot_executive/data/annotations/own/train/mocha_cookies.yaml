title: Mocha Drop Cookies
ingredients:
  - "1/2 cup butter"
  - "1 cup brown sugar"
  - "1 egg"
  - "1 1/2 cups flour"
  - "1/4 cup cocoa"
  - "1/2 teaspoon baking soda"
  - "1/2 cup pecans"
sentences:
  - {text: "Cream butter with brown sugar.", plan: "pour(butter); pour(brown_sugar); mix"}
  - {text: "Add the egg and beat well.", plan: "pour(eggs); mix"}
  - {text: "Chop the pecans.", plan: "cut(pecans)"}
  - {text: "Add flour, cocoa and baking soda.", plan: "pour(flour); pour(cocoa); pour(baking_soda)"}
  - {text: "Add the pecans last.", plan: "pour(pecans); mix"}
  - {text: "Drop by teaspoons onto a greased tray.", plan: "scrape"}
  - {text: "Bake about 12 minutes at 350°F.", plan: "preheat(350F); bake(12m)"}
  - {text: "Cool on racks.", plan: "cool"}
