risec: dev/137_Chicken_Eileen
title: Chicken Eileen
ingredients:
- stuffing
- chicken
- cheese
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 102]
  sha: 73c8f0d353
  plan: human
- span: [106, 176]
  sha: edeb03642a
  plan: human
- span: [180, 261]
  sha: c02402cfbf
  plan: sprinkle(cheese); sprinkle(stuffing)
- span: [265, 330]
  sha: f812d71e76
  plan: pour(chicken)
- span: [334, 541]
  sha: 23d01279dd
  plan: bake(25m, 350F); bake(2m)
