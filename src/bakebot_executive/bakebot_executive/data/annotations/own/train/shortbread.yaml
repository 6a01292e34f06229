title: Scottish Shortbread
ingredients:
  - "250g butter, softened"
  - "110g caster sugar"
  - "360g plain flour"
sentences:
  - {text: "Heat the oven to 160°C.", plan: "preheat(160)"}
  - {text: "Cream the butter and sugar together.", plan: "pour(butter); pour(sugar); mix"}
  - {text: "Work in the flour to make a smooth dough.", plan: "pour(flour); mix"}
  - {text: "Press the dough into a shallow tin.", plan: "scrape"}
  - {text: "Prick all over with a fork.", plan: "human"}
  - {text: "Bake for 45 minutes until pale golden.", plan: "bake(45m)"}
  - {text: "Cool in the tin.", plan: "cool"}
