title: Simple White Bread
ingredients:
  - "500g bread flour"
  - "7g instant yeast"
  - "1 tsp salt"
  - "300ml warm water"
  - "2 tbsp olive oil"
sentences:
  - {text: "Put the flour, yeast and salt in a large bowl.", plan: "pour(bread_flour); pour(yeast); pour(salt)"}
  - {text: "Pour in the water and the oil and mix to a soft dough.", plan: "pour(water); pour(olive_oil); mix"}
  - {text: "Knead for 10 minutes until smooth and elastic.", plan: "human"}
  - {text: "Leave to rise for 1 hour.", plan: "wait(1h)"}
  - {text: "Grease a loaf tin.", plan: "grease"}
  - {text: "Shape the dough into a loaf and put it in the tin.", plan: "human; scrape"}
  - {text: "Let it prove for 30 minutes.", plan: "wait(30m)"}
  - {text: "Bake at 220°C for 30 minutes.", plan: "preheat(220); bake(30m)"}
  - {text: "Cool on a wire rack.", plan: "cool"}
