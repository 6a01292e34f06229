risec: train/042_Asian_Ginger_Dressing
title: Asian Ginger Dressing
ingredients:
- garlic
- ginger
- olive oil
- rice vinegar
- soy sauce
- honey
- water
sentences:
- span: [3, 117]
  sha: df21edbe6c
  plan: pour(garlic); pour(ginger); pour(olive_oil); pour(rice_vinegar); pour(soy_sauce); pour(honey); pour(water);
    mix
- span: [121, 176]
  sha: ab493c6a96
  plan: human; mix
- span: [180, 262]
  sha: ec9ef3b576
  plan: human
- span: [266, 306]
  sha: 359808162c
  plan: cool; mix
- span: [310, 344]
  sha: cafe266079
  plan: human
