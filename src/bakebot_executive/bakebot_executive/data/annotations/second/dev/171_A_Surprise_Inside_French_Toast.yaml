risec: dev/171_A_Surprise_Inside_French_Toast
title: A Surprise Inside French Toast
ingredients:
- bread
- ricotta
- cottage cheese
- cream cheese
- sugar
- flavoring extract
- egg substitutes
- milk
sentences:
- span: [3, 39]
  sha: 6ea7334967
  plan: human
- span: [43, 57]
  sha: 53d6dad500
  plan: human
- span: [61, 131]
  sha: 237aed7b74
  plan: pour(ricotta); pour(cottage_cheese); pour(cream_cheese); mix
- span: [135, 193]
  sha: 28b73b0e41
  plan: pour(sugar); pour(flavoring_extract); mix
- span: [197, 246]
  sha: '4874747916'
  plan: human
- span: [250, 293]
  sha: d84d01d3e1
  plan: pour(egg_substitutes); pour(milk); mix
- span: [297, 340]
  sha: 6e377d30d4
  plan: human
- span: [344, 386]
  sha: deeb44ae47
  plan: human
- span: [390, 414]
  sha: aab75a315b
  plan: human
- span: [419, 500]
  sha: 0a7546c607
  plan: human
