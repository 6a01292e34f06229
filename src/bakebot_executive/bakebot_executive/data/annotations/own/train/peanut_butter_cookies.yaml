title: Peanut Butter Cookies
ingredients:
  - "1/2 cup butter"
  - "1/2 cup peanut butter"
  - "1/2 cup sugar"
  - "1/2 cup brown sugar"
  - "1 egg"
  - "1 1/4 cups flour"
  - "3/4 teaspoon baking soda"
sentences:
  - {text: "Cream the butter, peanut butter and both sugars.", plan: "pour(butter); pour(peanut_butter); pour(sugar); pour(brown_sugar); mix"}
  - {text: "Beat in the egg.", plan: "pour(eggs); mix"}
  - {text: "Blend in the flour and baking soda.", plan: "pour(flour); pour(baking_soda); mix"}
  - {text: "Cover and chill the dough for 1 hour.", plan: "human; refrigerate(1h)"}
  - {text: "Preheat the oven to 375°F.", plan: "preheat(375F)"}
  - {text: "Shape the dough into balls and put them on a baking sheet.", plan: "human; scrape"}
  - {text: "Flatten each ball with a fork in a criss-cross pattern.", plan: "human"}
  - {text: "Bake about 10 minutes, or until set.", plan: "bake(10m)"}
