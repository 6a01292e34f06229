risec: train/036_Atomic_Canuck_Chili
title: Atomic Canuck Chili
ingredients:
- ground beef
- onion
- crushed red pepper
- garlic powder
- seasoned pepper
- mushrooms
- baked beans
- kidney beans
- tomato paste
- sugar
- carrots
- celery
- peppers
- beer
- barbeque sauce
- hot sauce
sentences:
- span: [3, 134]
  sha: 3291aa64f1
  plan: human
- span: [138, 198]
  sha: 75d8d3734b
  plan: drain(ground_beef)
- span: [202, 350]
  sha: 6ebea58828
  plan: pour(mushrooms); pour(baked_beans); pour(kidney_beans); pour(tomato_paste); pour(sugar); pour(carrots);
    pour(celery); pour(peppers); pour(beer); pour(barbeque_sauce); mix
- span: [354, 404]
  sha: 803cee758d
  plan: sprinkle(hot_sauce); sprinkle(crushed_red_pepper)
- span: [408, 448]
  sha: 96470837b4
  plan: human
