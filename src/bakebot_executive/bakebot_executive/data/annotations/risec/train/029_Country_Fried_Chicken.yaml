risec: train/029_Country_Fried_Chicken
title: Country Fried Chicken
ingredients:
- flour
- egg
- milk
- chicken
- oil
sentences:
- span: [3, 73]
  sha: 95aa7dc544
  plan: pour(flour); mix
- span: [77, 118]
  sha: 38e50612c5
  plan: pour(egg); pour(milk); mix
- span: [122, 184]
  sha: '2898887540'
  plan: pour(chicken); mix
- span: [188, 255]
  sha: a30e3005cf
  plan: human; mix
- span: [259, 303]
  sha: 2b0d996a1a
  plan: human; wait(5m)
- span: [307, 335]
  sha: 162ce53a61
  plan: human
- span: [339, 383]
  sha: 11b0c181f4
  plan: human
- span: [387, 475]
  sha: 63f7eada1f
  plan: human
