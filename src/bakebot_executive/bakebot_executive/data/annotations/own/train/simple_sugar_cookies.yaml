title: Simple Sugar Cookies
ingredients:
  - "1 cup butter"
  - "1 1/2 cups sugar"
  - "1 egg"
  - "1 teaspoon vanilla"
  - "2 3/4 cups flour"
  - "1 teaspoon baking powder"
sentences:
  - {text: "Heat the oven to 190°C.", plan: "preheat(190)"}
  - {text: "Grease a baking sheet.", plan: "grease"}
  - {text: "Beat the butter and sugar together until fluffy.", plan: "pour(butter); pour(sugar); mix"}
  - {text: "Add the egg and vanilla and mix well.", plan: "pour(eggs); pour(vanilla_extract); mix"}
  - {text: "Sift in the flour and baking powder and stir to a stiff dough.", plan: "pour(flour); pour(baking_powder); mix"}
  - {text: "Roll the dough into small balls and place them on the baking sheet.", plan: "human; scrape"}
  - {text: "Bake 8 to 10 minutes, until the edges are golden.", plan: "bake(8m)"}
  - {text: "Let the cookies cool for 5 minutes on the sheet.", plan: "cool(5m)"}
