title: Cheese Scones
ingredients:
  - "225g self-raising flour"
  - "1 pinch salt"
  - "55g butter"
  - "75g grated cheddar cheese"
  - "150ml milk"
sentences:
  - {text: "Preheat the oven to 220°C and grease a baking tray.", plan: "preheat(220); grease"}
  - {text: "Mix together the flour and salt.", plan: "pour(self_raising_flour); pour(salt); mix"}
  - {text: "Rub in the butter.", plan: "pour(butter); mix"}
  - {text: "Stir in the cheese and then the milk to get a soft dough.", plan: "pour(cheddar_cheese); pour(milk); mix"}
  - {text: "Turn the dough onto a floured work surface and pat it out.", plan: "human"}
  - {text: "Cut out rounds and put them on the tray.", plan: "human; scrape"}
  - {text: "Bake for 12 minutes until well risen.", plan: "bake(12m)"}
