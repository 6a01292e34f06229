title: Quick'N Easy Sugar Cookies
ingredients:
  - "1 cup butter, softened"
  - "1 cup sugar"
  - "1 egg"
  - "1 teaspoon vanilla extract"
  - "2 1/2 cups flour"
  - "1 teaspoon baking powder"
  - "1/4 teaspoon salt"
sentences:
  - {text: "Preheat your oven to 375°F.", plan: "preheat(375F)"}
  - {text: "Using a large bowl, beat the butter and sugar until light and fluffy.", plan: "pour(butter); pour(sugar); mix"}
  - {text: "Beat in the egg and the vanilla extract.", plan: "pour(eggs); pour(vanilla_extract); mix"}
  - {text: "Gradually blend in the flour, baking powder and salt.", plan: "pour(flour); pour(baking_powder); pour(salt); mix"}
  - {text: "Roll rounded teaspoonfuls of dough into balls and set them on an ungreased cookie sheet.", plan: "human; scrape"}
  - {text: "Bake 8 to 10 minutes or until the edges are lightly browned.", plan: "bake(8m)"}
  - {text: "Let cool on the sheet for 2 minutes.", plan: "cool(2m)"}
