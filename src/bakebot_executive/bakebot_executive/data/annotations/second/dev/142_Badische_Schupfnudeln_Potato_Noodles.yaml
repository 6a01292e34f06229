risec: dev/142_Badische_Schupfnudeln_Potato_Noodles
title: Badische Schupfnudeln Potato Noodles
ingredients:
- potatoes
- flour
- egg
- parsley
- salt
- nutmeg
- lard
sentences:
- span: [3, 100]
  sha: cfe484ea9e
  plan: human
- span: [104, 139]
  sha: 0adb564ccf
  plan: human
- span: [143, 225]
  sha: a85d622c06
  plan: peel(potatoes); place(potatoes, cutting_board)
- span: [229, 262]
  sha: 9b2ab5224c
  plan: human
- span: [266, 306]
  sha: 5cce998ea8
  plan: pour(potatoes)
- span: [310, 356]
  sha: f36cf8ccf2
  plan: pour(flour); pour(egg); pour(parsley); pour(salt); pour(nutmeg); mix
- span: [360, 394]
  sha: 10249eba49
  plan: human
- span: [398, 455]
  sha: f86142703d
  plan: human
- span: [459, 521]
  sha: e8cadbd3c7
  plan: human
- span: [526, 591]
  sha: dc94a578b2
  plan: human
- span: [596, 621]
  sha: e8089eb03f
  plan: place(mixing_bowl)
- span: [626, 673]
  sha: 976fea9089
  plan: human
- span: [678, 761]
  sha: 26e0f9bf11
  plan: human
