risec: dev/148_Baked_Fettuccine_Lasagna
title: Baked Fettuccine Lasagna
ingredients:
- pasta
- beef
- onion
- bell pepper
- butter
- tomatoes
- mushrooms
- olives
- oregano
- cheddar cheese
- mozzarella cheese
- soup
- beef broth
- parmesan cheese
sentences:
- span: [3, 55]
  sha: 14b13f0413
  plan: human
- span: [59, 116]
  sha: 6f5a2fb314
  plan: human; drain(pasta)
- span: [120, 168]
  sha: d64596dada
  plan: human
- span: [172, 220]
  sha: aa2c230c84
  plan: drain(beef); human
- span: [224, 295]
  sha: 472de1ffbf
  plan: human
- span: [299, 371]
  sha: eebb151224
  plan: pour(tomatoes); pour(mushrooms); pour(olives); pour(beef); mix; sprinkle(oregano)
- span: [375, 397]
  sha: '1911883578'
  plan: human
- span: [401, 447]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [451, 490]
  sha: e02b840f47
  plan: grease
- span: [495, 681]
  sha: 092ce0fca9
  plan: pour(pasta); scrape; sprinkle(cheddar_cheese); sprinkle(mozzarella_cheese)
- span: [686, 700]
  sha: cfd7c5d355
  plan: human
- span: [705, 776]
  sha: e61e3e7525
  plan: pour(soup); pour(beef_broth); mix; scrape
- span: [781, 811]
  sha: e371d9ffd9
  plan: sprinkle(parmesan_cheese)
- span: [816, 885]
  sha: d1ebc6f189
  plan: bake(30m)
