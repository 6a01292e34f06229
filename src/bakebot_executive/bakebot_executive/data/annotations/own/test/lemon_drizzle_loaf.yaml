title: Lemon Drizzle Loaf
ingredients:
  - "175g butter, softened"
  - "175g caster sugar"
  - "3 eggs"
  - "175g self-raising flour"
  - "1 lemon"
  - "85g icing sugar"
sentences:
  - {text: "Heat the oven to 180°C and line a loaf tin with baking parchment.", plan: "preheat(180); grease"}
  - {text: "Beat together the butter and caster sugar until pale and creamy.", plan: "pour(butter); pour(sugar); mix"}
  - {text: "Add the eggs one by one, mixing well after each.", plan: "pour(eggs); mix"}
  - {text: "Fold in the self-raising flour.", plan: "pour(self_raising_flour); mix"}
  - {text: "Spoon the mixture into the tin and level the top.", plan: "scrape; human"}
  - {text: "Bake for 45 to 50 minutes until golden.", plan: "bake(45m)"}
  - {text: "Squeeze the juice from the lemon and mix it with the icing sugar.", plan: "human; pour(powdered_sugar); mix"}
  - {text: "Spoon the drizzle over the warm cake.", plan: "human"}
