title: Easy Focaccia
ingredients:
  - "500g bread flour"
  - "7g yeast"
  - "2 tsp salt"
  - "400ml water"
  - "4 tbsp olive oil"
sentences:
  - {text: "Mix the flour, yeast and salt in a bowl.", plan: "pour(bread_flour); pour(yeast); pour(salt); mix"}
  - {text: "Add the water and half the oil and stir to a wet dough.", plan: "pour(water); pour(olive_oil); mix"}
  - {text: "Cover and leave for 2 hours.", plan: "human; wait(2h)"}
  - {text: "Oil a baking tray.", plan: "grease"}
  - {text: "Tip the dough onto the tray.", plan: "scrape"}
  - {text: "Press dimples all over the dough with your fingers.", plan: "human"}
  - {text: "Bake at 220°C for 25 minutes.", plan: "preheat(220); bake(25m)"}
