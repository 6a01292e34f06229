title: Fudgy Brownies
ingredients:
  - "1/2 cup butter, melted"
  - "1 cup sugar"
  - "2 eggs"
  - "1 teaspoon vanilla extract"
  - "1/3 cup cocoa powder"
  - "1/2 cup flour"
  - "1/4 teaspoon salt"
  - "1/4 teaspoon baking powder"
sentences:
  - {text: "Preheat oven to 350°F (175°C).", plan: "preheat(350F)"}
  - {text: "Grease an 8 inch square pan.", plan: "grease"}
  - {text: "In a bowl, mix the melted butter with the sugar.", plan: "pour(butter); pour(sugar); mix"}
  - {text: "Beat in the eggs and vanilla.", plan: "pour(eggs); pour(vanilla_extract); mix"}
  - {text: "Add the cocoa, flour, salt and baking powder.", plan: "pour(cocoa); pour(flour); pour(salt); pour(baking_powder)"}
  - {text: "Stir until just combined.", plan: "mix"}
  - {text: "Spread the batter evenly into the prepared pan.", plan: "scrape"}
  - {text: "Bake for 25 minutes.", plan: "bake(25m)"}
  - {text: "Do not overbake.", plan: ""}
  - {text: "Cool before cutting into squares.", plan: "cool"}
