title: Herb Yeast Bread
ingredients:
  - "3 cups bread flour"
  - "1 packet yeast"
  - "1 teaspoon salt"
  - "1 1/4 cups warm water"
  - "2 tablespoons olive oil"
  - "1 tablespoon dried rosemary"
sentences:
  - {text: "Combine the flour, yeast, salt and rosemary in a large bowl.", plan: "pour(bread_flour); pour(yeast); pour(salt); pour(dried_rosemary); mix"}
  - {text: "Stir in the water and olive oil to make a soft dough.", plan: "pour(water); pour(olive_oil); mix"}
  - {text: "Knead the dough on a floured surface for 8 minutes.", plan: "human"}
  - {text: "Let the dough rise for 1 hour.", plan: "wait(1h)"}
  - {text: "Grease a baking sheet.", plan: "grease"}
  - {text: "Shape the dough into a round loaf and set it on the sheet.", plan: "human; scrape"}
  - {text: "Bake at 200°C for 30 minutes.", plan: "preheat(200); bake(30m)"}
  - {text: "Cool on a rack before slicing.", plan: "cool"}
