risec: train/061_Easy_Fried_Eggplant
title: Easy Fried Eggplant
ingredients:
- oil
- eggplant
- egg
- crumbs
sentences:
- span: [3, 53]
  sha: 3f7e1092ac
  plan: human
- span: [57, 122]
  sha: 8fe30f1d80
  plan: human
- span: [126, 181]
  sha: 03b73c2dd0
  plan: human
- span: [185, 207]
  sha: 706ea02ce1
  plan: drain(eggplant)
