risec: train/003_Basil_Burgers
title: Basil Burgers
ingredients:
- ground beef
- worcestershire sauce
- basil
- garlic salt
- pepper
sentences:
- span: [3, 42]
  sha: da980a86ad
  plan: human
- span: [46, 131]
  sha: 2874f0721e
  plan: pour(ground_beef); pour(worcestershire_sauce); pour(basil); pour(garlic_salt); pour(pepper); mix
- span: [135, 174]
  sha: aec08e6fd1
  plan: human
- span: [178, 338]
  sha: 7a1f82189f
  plan: human
- span: [342, 366]
  sha: 64ab863f67
  plan: human
