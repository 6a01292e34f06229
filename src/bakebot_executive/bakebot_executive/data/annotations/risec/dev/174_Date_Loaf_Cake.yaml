risec: dev/174_Date_Loaf_Cake
title: Date Loaf Cake
ingredients:
- dates
- brown sugar
- margarine
- water
- flour
- soda
- vanilla
sentences:
- span: [3, 49]
  sha: 7fed6355d5
  plan: preheat(400F)
- span: [53, 90]
  sha: 72294ed0e9
  plan: grease; human
- span: [94, 167]
  sha: 034aba356f
  plan: pour(dates); pour(brown_sugar); pour(margarine); pour(water); mix
- span: [171, 192]
  sha: 6b8fd0af7a
  plan: wait(15m)
- span: [196, 228]
  sha: d630efb8fe
  plan: pour(flour); pour(soda); pour(vanilla); mix
- span: [232, 262]
  sha: 05c435a5ae
  plan: scrape
- span: [266, 308]
  sha: 185cc1758d
  plan: bake(45m)
- span: [312, 326]
  sha: bde2950c1a
  plan: cool
