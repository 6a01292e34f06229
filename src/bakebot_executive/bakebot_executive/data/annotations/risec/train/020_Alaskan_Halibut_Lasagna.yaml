risec: train/020_Alaskan_Halibut_Lasagna
title: Alaskan Halibut Lasagna
ingredients:
- butter
- halibut
- garlic
- thyme
- flour
- salt
- broth
- cream
- noodles
- cheese
- parsley
sentences:
- span: [3, 66]
  sha: 72cab57d40
  plan: human
- span: [70, 100]
  sha: 49bd3b8b8d
  plan: pour(halibut); pour(garlic); pour(thyme)
- span: [104, 164]
  sha: af70fdce13
  plan: human
- span: [168, 189]
  sha: 8aae8c6080
  plan: human
- span: [193, 233]
  sha: 884dd44d1d
  plan: pour(butter)
- span: [237, 307]
  sha: a771e6252d
  plan: pour(flour); pour(salt); mix; human; mix
- span: [311, 341]
  sha: 2482775ee5
  plan: pour(broth); pour(cream)
- span: [345, 409]
  sha: 6467a86ca0
  plan: human; mix
- span: [413, 504]
  sha: 7b9f09f8e2
  plan: pour(noodles); pour(cheese); scrape
- span: [509, 523]
  sha: cfd7c5d355
  plan: human
- span: [528, 575]
  sha: 1d231e4d11
  plan: human; bake(20m, 350F)
- span: [580, 628]
  sha: e51c456fda
  plan: human; bake(20m)
- span: [633, 669]
  sha: 969bd6abcb
  plan: wait(15m)
- span: [674, 707]
  sha: cae123efc1
  plan: sprinkle(parsley)
