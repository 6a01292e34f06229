title: Meringues
ingredients:
  - "4 egg whites"
  - "1 cup caster sugar"
sentences:
  - {text: "Heat oven to 110°C and line two trays with baking paper.", plan: "preheat(110); grease"}
  - {text: "Whisk the egg whites until stiff.", plan: "pour(egg_whites); mix"}
  - {text: "Add the sugar a spoonful at a time, whisking constantly.", plan: "pour(sugar); mix"}
  - {text: "Spoon the meringue onto the trays.", plan: "scrape"}
  - {text: "Bake for 1 hour.", plan: "bake(1h)"}
  - {text: "Turn off the oven and leave the meringues inside to dry.", plan: "human"}
