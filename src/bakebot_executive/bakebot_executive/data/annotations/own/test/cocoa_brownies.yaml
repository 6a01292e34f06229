title: Cocoa Brownies
ingredients:
  - "1/2 cup vegetable oil"
  - "1 cup sugar"
  - "1 teaspoon vanilla"
  - "2 eggs"
  - "1/2 cup flour"
  - "1/3 cup cocoa powder"
  - "1/4 teaspoon baking powder"
  - "1/4 teaspoon salt"
sentences:
  - {text: "Heat the oven to 350 degrees F and grease a square baking pan.", plan: "preheat(350F); grease"}
  - {text: "Combine the oil, sugar and vanilla in a mixing bowl.", plan: "pour(vegetable_oil); pour(sugar); pour(vanilla_extract); mix"}
  - {text: "Beat in the eggs.", plan: "pour(eggs); mix"}
  - {text: "Stir in the flour, cocoa, baking powder and salt until blended.", plan: "pour(flour); pour(cocoa); pour(baking_powder); pour(salt); mix"}
  - {text: "Spread the batter in the pan.", plan: "scrape"}
  - {text: "Bake for 20 to 25 minutes.", plan: "bake(20m)"}
  - {text: "Cool completely in the pan on a wire rack.", plan: "cool"}
