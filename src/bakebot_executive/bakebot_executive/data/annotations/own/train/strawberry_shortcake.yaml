title: Strawberry Shortcake
ingredients:
  - "2 cups strawberries"
  - "1/4 cup sugar"
  - "2 cups flour"
  - "1 tablespoon baking powder"
  - "1/3 cup butter"
  - "3/4 cup milk"
sentences:
  - {text: "Hull and halve the strawberries.", plan: "human; halve(strawberries)"}
  - {text: "Set the strawberries aside on the cutting board.", plan: "place(strawberries, cutting_board)"}
  - {text: "Heat the oven to 425°F.", plan: "preheat(425F)"}
  - {text: "Mix the flour, sugar and baking powder.", plan: "pour(flour); pour(sugar); pour(baking_powder); mix"}
  - {text: "Cut in the butter until the mixture looks like coarse crumbs.", plan: "pour(butter); mix"}
  - {text: "Stir in the milk just until blended.", plan: "pour(milk); mix"}
  - {text: "Drop the dough in 6 mounds onto an ungreased sheet.", plan: "scrape"}
  - {text: "Bake 12 to 15 minutes.", plan: "bake(12m)"}
  - {text: "Split the warm shortcakes and fill them with the strawberries.", plan: "human"}
