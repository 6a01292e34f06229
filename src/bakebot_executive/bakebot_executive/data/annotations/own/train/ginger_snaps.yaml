title: Ginger Snaps
ingredients:
  - "3/4 cup shortening"
  - "1 cup sugar"
  - "1 egg"
  - "1/4 cup molasses"
  - "2 cups flour"
  - "2 teaspoons baking soda"
  - "1 tablespoon ginger"
  - "1 teaspoon cinnamon"
sentences:
  - {text: "Preheat the oven to 175°C.", plan: "preheat(175)"}
  - {text: "Cream the shortening and sugar.", plan: "pour(shortening); pour(sugar); mix"}
  - {text: "Beat in the egg and molasses.", plan: "pour(eggs); pour(molasses); mix"}
  - {text: "Sift the flour, baking soda, ginger and cinnamon together and add them.", plan: "pour(flour); pour(baking_soda); pour(ginger); pour(cinnamon)"}
  - {text: "Mix thoroughly.", plan: "mix"}
  - {text: "Roll into walnut-sized balls and place 2 inches apart on a baking sheet.", plan: "human; scrape"}
  - {text: "Bake for 10 minutes.", plan: "bake(10m)"}
  - {text: "Enjoy!", plan: ""}
