title: Butter Cookies
ingredients:
  - "200g butter"
  - "100g icing sugar"
  - "1 egg yolk"
  - "250g flour"
sentences:
  - {text: "Soften the butter in a large bowl.", plan: "pour(butter); mix"}
  - {text: "Add the icing sugar and beat until light.", plan: "pour(powdered_sugar); mix"}
  - {text: "Add the egg yolk.", plan: "pour(egg_yolk)"}
  - {text: "Add the flour and mix to a soft dough.", plan: "pour(flour); mix"}
  - {text: "Place teaspoonfuls on a baking tray.", plan: "scrape"}
  - {text: "Bake at 170°C for 12 minutes.", plan: "preheat(170); bake(12m)"}
  - {text: "Cool on the tray.", plan: "cool"}
