risec: train/120_Grandmas_Gnocchi
title: Grandmas Gnocchi
ingredients:
- potatoes
- salt
- egg
- olive oil
- flour
sentences:
- span: [3, 47]
  sha: 79d0025eed
  plan: human
- span: [51, 123]
  sha: 97ab4a8cf0
  plan: human
- span: [127, 158]
  sha: f6e523082f
  plan: drain(potatoes); cool; peel(potatoes)
- span: [162, 209]
  sha: a8d26493ae
  plan: sprinkle(salt); human
- span: [213, 264]
  sha: a8e9660d81
  plan: pour(potatoes); pour(egg); pour(olive_oil); mix
- span: [268, 311]
  sha: b234783180
  plan: pour(flour); human
- span: [315, 365]
  sha: e63038ff97
  plan: human
- span: [369, 403]
  sha: 89185dc725
  plan: human
- span: [407, 459]
  sha: 14b13f0413
  plan: human
- span: [464, 540]
  sha: d2a80186d0
  plan: human
- span: [545, 568]
  sha: daa5d6888e
  plan: human
