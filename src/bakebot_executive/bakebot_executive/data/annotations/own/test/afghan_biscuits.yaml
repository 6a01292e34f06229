title: Afghan Biscuits
source: BakeBot (Bollini et al.), Fig. 4 (recipe text quoted from the figure)
ingredients:
  - "200g (7 oz) butter"
  - "75g (3 oz) sugar"
  - "175g (6 oz) flour"
  - "25g (1 oz) cocoa powder"
  - "50g cornflakes (or crushed weetbix)"
sentences:
  - {text: "Soften butter.", plan: "pour(butter); mix"}
  - {text: "Add sugar and beat to a cream.", plan: "pour(sugar); mix"}
  - {text: "Add flour and cocoa.", plan: "pour(flour); pour(cocoa)"}
  - {text: "Add cornflakes last.", plan: "pour(cornflakes); mix"}
  - {text: "Put spoonfuls on a greased oven tray.", plan: "scrape"}
  - {text: "Bake about 15 minutes at 180°C (350°F).", plan: "preheat(180); bake(15m)"}
