title: Quick Cinnamon Swirl Loaf
ingredients:
  - "2 cups flour"
  - "1 cup sugar"
  - "2 teaspoons baking powder"
  - "1/2 teaspoon salt"
  - "1 cup milk"
  - "1 egg"
  - "1/3 cup vegetable oil"
  - "2 teaspoons cinnamon"
  - "2 tablespoons brown sugar"
sentences:
  - {text: "Preheat oven to 350°F.", plan: "preheat(350F)"}
  - {text: "Grease a loaf pan.", plan: "grease"}
  - {text: "Whisk flour, sugar, baking powder and salt together.", plan: "pour(flour); pour(sugar); pour(baking_powder); pour(salt); mix"}
  - {text: "Beat in milk, egg and oil.", plan: "pour(milk); pour(eggs); pour(vegetable_oil); mix"}
  - {text: "Pour half the batter into the pan.", plan: "scrape"}
  - {text: "Sprinkle with the cinnamon and brown sugar.", plan: "sprinkle(cinnamon); sprinkle(brown_sugar)"}
  - {text: "Bake 45 minutes.", plan: "bake(45m)"}
  - {text: "Cool 10 minutes on a rack.", plan: "cool(10m)"}
