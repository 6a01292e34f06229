risec: train/076_Eggplant_and_Pepper_Parmesan_Sandwiches
title: Eggplant and Pepper Parmesan Sandwiches
ingredients:
- eggplant
- red bell pepper
- salt
- pepper
- baguette
- goat cheese
- tapenade
- parmesan cheese
sentences:
- span: [3, 28]
  sha: e9c65f4cf6
  plan: human
- span: [32, 129]
  sha: d1a8ad8091
  plan: pour(eggplant); pour(red_bell_pepper); sprinkle(salt); sprinkle(pepper)
- span: [133, 190]
  sha: 2bb60ca0ed
  plan: human
- span: [194, 226]
  sha: f000cf36d4
  plan: halve(baguette)
- span: [230, 288]
  sha: e0ec3f80bd
  plan: human
- span: [292, 363]
  sha: efd24ea718
  plan: human; sprinkle(parmesan_cheese)
- span: [367, 399]
  sha: b7ec8a3363
  plan: human
- span: [403, 421]
  sha: cb45210077
  plan: human
- span: [425, 443]
  sha: 092e845407
  plan: human
