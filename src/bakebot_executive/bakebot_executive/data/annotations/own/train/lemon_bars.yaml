title: Lemon Bars
ingredients:
  - "1 cup butter, softened"
  - "1/2 cup powdered sugar"
  - "2 cups flour"
  - "4 eggs"
  - "1 1/2 cups sugar"
  - "1/2 cup lemon juice"
sentences:
  - {text: "Preheat the oven to 350°F.", plan: "preheat(350F)"}
  - {text: "Blend the softened butter, powdered sugar and flour.", plan: "pour(butter); pour(powdered_sugar); pour(flour); mix"}
  - {text: "Press into the bottom of an ungreased 9x13 inch pan.", plan: "scrape"}
  - {text: "Bake for 15 minutes, until firm and golden.", plan: "bake(15m)"}
  - {text: "Whisk the eggs, sugar and lemon juice together.", plan: "pour(eggs); pour(sugar); pour(lemon_juice); mix"}
  - {text: "Pour the filling over the baked crust.", plan: "scrape"}
  - {text: "Bake for an additional 20 minutes.", plan: "bake(20m)"}
  - {text: "Let cool, then chill in the refrigerator for 2 hours.", plan: "cool; refrigerate(2h)"}
