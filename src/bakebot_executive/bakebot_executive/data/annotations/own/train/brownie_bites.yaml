title: Walnut Brownies
ingredients:
  - "1 cup walnuts"
  - "1/2 cup butter, softened"
  - "1 cup sugar"
  - "2 eggs"
  - "1/2 cup flour"
  - "1/3 cup cocoa"
  - "1/4 teaspoon salt"
sentences:
  - {text: "Preheat the oven to 180°C and grease a square tin.", plan: "preheat(180); grease"}
  - {text: "Chop the walnuts roughly.", plan: "cut(walnuts)"}
  - {text: "Cream the butter and sugar, then beat in the eggs.", plan: "pour(butter); pour(sugar); mix; pour(eggs); mix"}
  - {text: "Add flour, cocoa and salt.", plan: "pour(flour); pour(cocoa); pour(salt)"}
  - {text: "Add walnuts last.", plan: "pour(walnuts); mix"}
  - {text: "Spread in the tin.", plan: "scrape"}
  - {text: "Bake for 30 minutes at 180°C.", plan: "bake(30m)"}
