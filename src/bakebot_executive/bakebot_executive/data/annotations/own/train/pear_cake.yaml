title: Spiced Pear Cake
ingredients:
  - "3 pears"
  - "1 cup sugar"
  - "1/2 cup vegetable oil"
  - "2 eggs"
  - "1 1/2 cups flour"
  - "1 teaspoon baking soda"
  - "1 teaspoon ginger"
sentences:
  - {text: "Preheat the oven to 180°C and grease a cake pan.", plan: "preheat(180); grease"}
  - {text: "Peel, core and quarter the pears.", plan: "peel(pears); core(pears); halve(pears); quarter(pears)"}
  - {text: "Beat the sugar, oil and eggs.", plan: "pour(sugar); pour(vegetable_oil); pour(eggs); mix"}
  - {text: "Stir in the flour, baking soda and ginger.", plan: "pour(flour); pour(baking_soda); pour(ginger); mix"}
  - {text: "Scrape the batter into the pan.", plan: "scrape"}
  - {text: "Arrange the pears on top of the batter.", plan: "sprinkle(pears)"}
  - {text: "Bake for 50 minutes.", plan: "bake(50m)"}
  - {text: "Let the cake rest for 15 minutes.", plan: "wait(15m)"}
