risec: dev/129_Best_Ever_Tuna_Salad
title: Best Ever Tuna Salad
ingredients:
- eggs
- tuna
- crabmeat
- mayonnaise
- sour cream
- mustard
- dill weed
- lemon pepper
- dill
- sweet relish
- onion
sentences:
- span: [3, 54]
  sha: e60e18fe03
  plan: pour(eggs); human
- span: [58, 113]
  sha: 95ac3e6457
  plan: human
- span: [117, 176]
  sha: 1c666766ac
  plan: human; wait(10m)
- span: [180, 230]
  sha: ba4bd82d8b
  plan: human; cool; human
- span: [234, 311]
  sha: b670fc8aaa
  plan: pour(tuna); pour(crabmeat); pour(mayonnaise); pour(sour_cream); pour(mustard); mix
- span: [315, 401]
  sha: b861d67d3a
  plan: pour(dill_weed); pour(lemon_pepper); pour(dill); pour(sweet_relish); pour(onion); mix
- span: [405, 420]
  sha: 6325d246c4
  plan: mix
