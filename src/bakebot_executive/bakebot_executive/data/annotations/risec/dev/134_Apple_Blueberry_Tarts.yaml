risec: dev/134_Apple_Blueberry_Tarts
title: Apple Blueberry Tarts
ingredients:
- apples
- blueberries
- sugar substitute
- apple pie spice
- whole wheat pastry flour
- kosher salt
- oil
- milk
sentences:
- span: [3, 115]
  sha: f05496f44f
  plan: pour(apples); pour(blueberries); pour(sugar_substitute); pour(apple_pie_spice); mix; place(mixing_bowl)
- span: [119, 232]
  sha: 95596ff82f
  plan: pour(whole_wheat_pastry_flour); pour(kosher_salt); mix
- span: [236, 282]
  sha: bd79798469
  plan: pour(oil); pour(milk)
- span: [286, 338]
  sha: aa4ea30620
  plan: mix
- span: [342, 371]
  sha: 09743084aa
  plan: human
- span: [375, 518]
  sha: 2bdfb6d5c7
  plan: scrape
- span: [522, 567]
  sha: c380b5cc25
  plan: human
- span: [571, 611]
  sha: 0316d7a953
  plan: human
- span: [615, 703]
  sha: 9fb7b8f1ee
  plan: human
- span: [708, 765]
  sha: 39349309fe
  plan: bake(20m, 375F); human
- span: [770, 822]
  sha: 9900deca0c
  plan: bake(20m)
- span: [827, 879]
  sha: c1840f2639
  plan: cool(15m)
- span: [884, 920]
  sha: 9d8133da1f
  plan: human
- span: [925, 944]
  sha: ece763966b
  plan: human
