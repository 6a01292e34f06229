risec: train/043_Campfire_Angel_Food_Yummies
title: Campfire Angel Food Yummies
ingredients:
- angel food cake
- condensed milk
- coconut flakes
sentences:
- span: [3, 97]
  sha: e9e71ceb84
  plan: human
- span: [101, 174]
  sha: c00faf3ae5
  plan: human
