title: Double Chocolate Muffins
ingredients:
  - "2 cups flour"
  - "1/2 cup cocoa"
  - "3/4 cup sugar"
  - "2 teaspoons baking powder"
  - "1 cup milk"
  - "1/2 cup vegetable oil"
  - "1 egg"
  - "1 cup chocolate chips"
sentences:
  - {text: "Preheat the oven to 200°C.", plan: "preheat(200)"}
  - {text: "Line a muffin tray with paper cases.", plan: "grease"}
  - {text: "Sift the flour and cocoa into a bowl.", plan: "pour(flour); pour(cocoa)"}
  - {text: "Add the sugar and baking powder.", plan: "pour(sugar); pour(baking_powder)"}
  - {text: "Whisk the milk, oil and egg in and stir well.", plan: "pour(milk); pour(vegetable_oil); pour(eggs); mix; mix"}
  - {text: "Add the chocolate chips last.", plan: "pour(chocolate_chips); mix"}
  - {text: "Spoon into the cases.", plan: "scrape"}
  - {text: "Bake for 20 minutes.", plan: "bake(20m)"}
  - {text: "Makes 12 muffins.", plan: ""}
