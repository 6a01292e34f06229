risec: train/026_British_Bread_Pudding
title: British Bread Pudding
ingredients:
- bread
- milk
- egg
- butter
- raisins
- mixed fruit
- brown sugar
- nutmeg
- cinnamon
sentences:
- span: [3, 49]
  sha: 76eb6fe42a
  plan: preheat(375F)
- span: [53, 130]
  sha: 04c6f91800
  plan: pour(bread); pour(milk); mix; place(mixing_bowl); wait(5m)
- span: [134, 216]
  sha: f9f6893d57
  plan: pour(egg); pour(butter); pour(raisins); pour(mixed_fruit); pour(brown_sugar); pour(nutmeg); pour(cinnamon);
    mix
- span: [220, 229]
  sha: b4540a6dea
  plan: mix
- span: [233, 284]
  sha: 0a1cfdb0bd
  plan: scrape
- span: [288, 360]
  sha: 97b3868523
  plan: bake(35m)
- span: [364, 415]
  sha: 3ccf6aab35
  plan: cool; human
