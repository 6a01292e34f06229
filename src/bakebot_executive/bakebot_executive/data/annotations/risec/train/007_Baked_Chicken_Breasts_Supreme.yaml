risec: train/007_Baked_Chicken_Breasts_Supreme
title: Baked Chicken Breasts Supreme
ingredients:
- chicken
- crumbs
sentences:
- span: [3, 52]
  sha: 86cb78b959
  plan: ''
  reason: combining verb with an empty vessel (the eight ingredients are not named in the text)
- span: [56, 98]
  sha: 7b58b379a0
  plan: pour(chicken); human
- span: [102, 151]
  sha: 8453ed63d2
  plan: human; refrigerate(8h)
- span: [155, 213]
  sha: c57d30320e
  plan: human
- span: [217, 249]
  sha: 0097f7050e
  plan: scrape
- span: [253, 326]
  sha: ff15c791d6
  plan: bake(45m, 350F)
