risec: train/118_Fast_and_Delicious_Black_Bean_Soup
title: Fast and Delicious Black Bean Soup
ingredients:
- oil
- onion
- bell pepper
- carrot
- garlic
- black beans
- chicken broth
- ham
- cumin
- salt
- pepper
- cheddar cheese
- sour cream
sentences:
- span: [3, 48]
  sha: 21a5310310
  plan: human
- span: [52, 137]
  sha: 024dcbe737
  plan: pour(onion); pour(bell_pepper); pour(carrot); pour(garlic); mix; human
- span: [141, 184]
  sha: 20b2db3ae7
  plan: pour(black_beans); pour(chicken_broth); mix
- span: [188, 244]
  sha: 348cfb97eb
  plan: mix
- span: [248, 265]
  sha: a84942c1cf
  plan: mix
- span: [269, 290]
  sha: 7e1f101c4d
  plan: human
- span: [294, 313]
  sha: 2d2671ced6
  plan: human
- span: [317, 353]
  sha: 322f3997f0
  plan: pour(ham); pour(cumin); pour(salt); pour(pepper); mix
- span: [357, 375]
  sha: 205cf75972
  plan: human
- span: [380, 432]
  sha: f0d547e4e9
  plan: sprinkle(cheddar_cheese); sprinkle(sour_cream)
