title: One Bowl Chocolate Cake
ingredients:
  - "2 cups sugar"
  - "1 3/4 cups flour"
  - "3/4 cup cocoa"
  - "1 1/2 teaspoons baking powder"
  - "1 1/2 teaspoons baking soda"
  - "1 teaspoon salt"
  - "2 eggs"
  - "1 cup milk"
  - "1/2 cup vegetable oil"
  - "2 teaspoons vanilla"
  - "1 cup boiling water"
sentences:
  - {text: "Heat oven to 350°F.", plan: "preheat(350F)"}
  - {text: "Grease and flour two round baking pans.", plan: "grease"}
  - {text: "Stir together sugar, flour, cocoa, baking powder, baking soda and salt in a large bowl.", plan: "pour(sugar); pour(flour); pour(cocoa); pour(baking_powder); pour(baking_soda); pour(salt); mix"}
  - {text: "Add eggs, milk, oil and vanilla; beat on medium speed for 2 minutes.", plan: "pour(eggs); pour(milk); pour(vegetable_oil); pour(vanilla_extract); mix"}
  - {text: "Stir in the boiling water.", plan: "pour(water); mix"}
  - {text: "The batter will be thin.", plan: "", reason: description}
  - {text: "Pour into the prepared pans.", plan: "scrape"}
  - {text: "Bake 30 to 35 minutes.", plan: "bake(30m)"}
  - {text: "Cool 10 minutes and remove from the pans.", plan: "cool(10m); human"}
