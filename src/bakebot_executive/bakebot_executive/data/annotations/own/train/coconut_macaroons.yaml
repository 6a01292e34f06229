title: Coconut Macaroons
ingredients:
  - "3 egg whites"
  - "1/2 cup sugar"
  - "1/4 teaspoon salt"
  - "1 teaspoon vanilla extract"
  - "2 1/2 cups shredded coconut"
sentences:
  - {text: "Heat the oven to 325°F and line a baking sheet with parchment.", plan: "preheat(325F); grease"}
  - {text: "Whisk the egg whites, sugar, salt and vanilla.", plan: "pour(egg_whites); pour(sugar); pour(salt); pour(vanilla_extract); mix"}
  - {text: "Fold in the coconut.", plan: "pour(coconut); mix"}
  - {text: "Scoop mounds of the mixture onto the lined sheet.", plan: "scrape"}
  - {text: "Bake until golden, about 20 minutes.", plan: "bake(20m)"}
  - {text: "Let cool on the sheet.", plan: "cool"}
