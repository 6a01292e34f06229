title: Jam Thumbprint Cookies
ingredients:
  - "1 cup butter"
  - "2/3 cup sugar"
  - "1/2 teaspoon almond extract"
  - "2 cups flour"
  - "1/2 cup jam"
sentences:
  - {text: "Preheat oven to 350 degrees F (175 degrees C).", plan: "preheat(350F)"}
  - {text: "In a medium bowl, cream together butter and sugar until smooth.", plan: "pour(butter); pour(sugar); mix"}
  - {text: "Mix in almond extract.", plan: "pour(almond_extract); mix"}
  - {text: "Mix in flour until a dough forms.", plan: "pour(flour); mix"}
  - {text: "Roll into 1 inch balls and place on cookie sheets.", plan: "human; scrape"}
  - {text: "Make a small hole in the center of each ball and fill with jam.", plan: "human"}
  - {text: "Bake for 14 to 18 minutes.", plan: "bake(14m)"}
