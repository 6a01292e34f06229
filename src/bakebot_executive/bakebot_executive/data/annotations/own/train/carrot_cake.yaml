title: Carrot Cake
ingredients:
  - "3 carrots"
  - "2 cups flour"
  - "2 teaspoons baking soda"
  - "2 teaspoons cinnamon"
  - "1/2 teaspoon salt"
  - "4 eggs"
  - "1 1/4 cups vegetable oil"
  - "2 cups sugar"
  - "1 cup walnuts"
sentences:
  - {text: "Preheat oven to 350 degrees F.", plan: "preheat(350F)"}
  - {text: "Grease a 9x13 inch pan.", plan: "grease"}
  - {text: "Peel the carrots and cut them into small pieces.", plan: "peel(carrots); cut(carrots)"}
  - {text: "Chop the walnuts.", plan: "cut(walnuts)"}
  - {text: "In a large bowl, beat together eggs, oil and sugar.", plan: "pour(eggs); pour(vegetable_oil); pour(sugar); mix"}
  - {text: "Mix in flour, baking soda, cinnamon and salt.", plan: "pour(flour); pour(baking_soda); pour(cinnamon); pour(salt); mix"}
  - {text: "Stir in the carrots and walnuts.", plan: "pour(carrots); pour(walnuts); mix"}
  - {text: "Pour into the prepared pan.", plan: "scrape"}
  - {text: "Bake for 40 to 45 minutes.", plan: "bake(40m)"}
  - {text: "Let cool in the pan for 10 minutes.", plan: "cool(10m)"}
  - {text: "Frost with cream cheese icing.", plan: "human"}
