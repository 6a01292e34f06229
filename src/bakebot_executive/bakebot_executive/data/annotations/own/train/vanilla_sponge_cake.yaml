title: Vanilla Sponge Cake
ingredients:
  - "225g butter, softened"
  - "225g caster sugar"
  - "4 eggs"
  - "225g self-raising flour"
  - "2 tbsp milk"
  - "1 tsp vanilla extract"
sentences:
  - {text: "Preheat the oven to 180°C.", plan: "preheat(180)"}
  - {text: "Grease and line a cake tin.", plan: "grease"}
  - {text: "Put the butter and sugar in a bowl and beat until pale.", plan: "pour(butter); pour(sugar); mix"}
  - {text: "Add the eggs, one at a time, beating after each.", plan: "pour(eggs); mix"}
  - {text: "Fold in the flour.", plan: "pour(self_raising_flour); mix"}
  - {text: "Stir in the milk and vanilla extract.", plan: "pour(milk); pour(vanilla_extract); mix"}
  - {text: "Spoon the mixture into the tin and smooth the top.", plan: "scrape; human"}
  - {text: "Bake for 25 minutes until golden and springy.", plan: "bake(25m)"}
  - {text: "Leave to cool in the tin for 10 minutes.", plan: "cool(10m)"}
