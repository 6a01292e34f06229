title: Ginger Biscuits
ingredients:
  - "100g butter"
  - "100g golden syrup"
  - "350g plain flour"
  - "1 tsp bicarbonate of soda"
  - "2 tsp ground ginger"
  - "175g brown sugar"
  - "1 egg"
sentences:
  - {text: "Preheat the oven to 190°C.", plan: "preheat(190)"}
  - {text: "Line two baking trays.", plan: "grease"}
  - {text: "Melt the butter and golden syrup in a small pan.", plan: "human"}
  - {text: "Put the flour, bicarbonate of soda, ginger and brown sugar into a bowl.", plan: "pour(flour); pour(baking_soda); pour(ginger); pour(brown_sugar)"}
  - {text: "Add the melted butter mixture and the egg and mix to a dough.", plan: "pour(butter); pour(golden_syrup); pour(eggs); mix"}
  - {text: "Roll into balls and place on the trays.", plan: "human; scrape"}
  - {text: "Bake for 12 to 15 minutes.", plan: "bake(12m)"}
