title: Coconut Drop Cookies
ingredients:
  - "1/2 cup butter"
  - "1/2 cup sugar"
  - "1 egg"
  - "1 cup flour"
  - "1/2 teaspoon baking powder"
  - "1 cup coconut"
sentences:
  - {text: "Preheat oven to 350 degrees.", plan: "preheat(350F)"}
  - {text: "Beat the butter and sugar together.", plan: "pour(butter); pour(sugar); mix"}
  - {text: "Add the egg and beat until smooth.", plan: "pour(eggs); mix"}
  - {text: "Add the flour and baking powder.", plan: "pour(flour); pour(baking_powder)"}
  - {text: "Add the coconut last and mix well.", plan: "pour(coconut); mix"}
  - {text: "Drop teaspoonfuls on a greased cookie sheet.", plan: "scrape"}
  - {text: "Bake 10 minutes.", plan: "bake(10m)"}
  - {text: "Makes about 30 cookies.", plan: ""}
