title: Flourless Chocolate Cake
ingredients:
  - "200g dark chocolate"
  - "150g butter"
  - "150g sugar"
  - "4 eggs"
  - "30g cocoa"
sentences:
  - {text: "Heat the oven to 170°C and line a round tin.", plan: "preheat(170); grease"}
  - {text: "Melt the chocolate with the butter over a pan of simmering water.", plan: "human"}
  - {text: "Pour the melted chocolate and butter into a bowl.", plan: "pour(dark_chocolate); pour(butter)"}
  - {text: "Whisk in the sugar, then the eggs one by one.", plan: "pour(sugar); pour(eggs); mix"}
  - {text: "Sift over the cocoa and fold it in.", plan: "pour(cocoa); mix"}
  - {text: "Pour into the tin.", plan: "scrape"}
  - {text: "Bake for 35 minutes.", plan: "bake(35m)"}
  - {text: "Chill overnight before serving.", plan: "refrigerate(8h)"}
