title: Cocoa Crinkle Cookies
ingredients:
  - "1 cup sugar"
  - "1/4 cup vegetable oil"
  - "1/2 cup cocoa"
  - "2 eggs"
  - "1 teaspoon vanilla"
  - "1 cup flour"
  - "1 teaspoon baking powder"
  - "1/4 cup powdered sugar"
sentences:
  - {text: "Mix the sugar, oil and cocoa in a bowl.", plan: "pour(sugar); pour(vegetable_oil); pour(cocoa); mix"}
  - {text: "Beat in the eggs and vanilla.", plan: "pour(eggs); pour(vanilla_extract); mix"}
  - {text: "Stir in the flour and baking powder.", plan: "pour(flour); pour(baking_powder); mix"}
  - {text: "Cover and refrigerate the dough for at least 3 hours.", plan: "human; refrigerate(3h)"}
  - {text: "Heat the oven to 350°F and grease a cookie sheet.", plan: "preheat(350F); grease"}
  - {text: "Drop teaspoonfuls of dough onto the cookie sheet.", plan: "scrape"}
  - {text: "Dust with powdered sugar.", plan: "sprinkle(powdered_sugar)"}
  - {text: "Bake 10 to 12 minutes.", plan: "bake(10m)"}
