risec: train/033_Cold_Cocoa_Smoothie
title: Cold Cocoa Smoothie
ingredients:
- ice cream
- milk
- whipped cream
- hot chocolate mix
- cookies
sentences:
- span: [3, 95]
  sha: 2c81cafbd1
  plan: pour(ice_cream); pour(milk); pour(whipped_cream); pour(hot_chocolate_mix); pour(cookies); mix
- span: [99, 118]
  sha: 66c19720ce
  plan: mix
- span: [122, 154]
  sha: 42af251bc6
  plan: human
