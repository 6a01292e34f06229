title: Apple Crumble
ingredients:
  - "4 apples"
  - "2 tbsp lemon juice"
  - "1 cup flour"
  - "1/2 cup brown sugar"
  - "1 teaspoon cinnamon"
  - "1/2 cup cold butter"
sentences:
  - {text: "Preheat the oven to 190°C.", plan: "preheat(190)"}
  - {text: "Peel and core the apples.", plan: "peel(apples); core(apples)"}
  - {text: "Slice the apples thinly.", plan: "slice(apples)"}
  - {text: "Toss the apple slices with the lemon juice in the mixing bowl.", plan: "pour(apples); pour(lemon_juice); mix"}
  - {text: "Spread the apples in a baking dish.", plan: "scrape"}
  - {text: "In the same bowl, mix the flour, brown sugar and cinnamon.", plan: "pour(flour); pour(brown_sugar); pour(cinnamon); mix"}
  - {text: "Rub in the butter until crumbly.", plan: "pour(butter); mix"}
  - {text: "Scatter the crumble over the apples.", plan: "scrape"}
  - {text: "Bake for 40 minutes.", plan: "bake(40m)"}
  - {text: "Serve warm with custard.", plan: "human"}
