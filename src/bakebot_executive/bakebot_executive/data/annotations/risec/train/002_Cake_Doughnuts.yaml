risec: train/002_Cake_Doughnuts
title: Cake Doughnuts
ingredients:
- flour
- sugar
- baking powder
- salt
- cinnamon
- nutmeg
- milk
- egg
- butter
- vanilla
- oil
sentences:
- span: [3, 115]
  sha: 3055c6e6ca
  plan: pour(flour); pour(sugar); pour(baking_powder); pour(salt); pour(cinnamon); pour(nutmeg); mix
- span: [119, 192]
  sha: 77697bb8df
  plan: human; pour(milk); pour(egg); pour(butter); pour(vanilla)
- span: [196, 219]
  sha: c3440ed19f
  plan: mix
- span: [223, 256]
  sha: a3ef15588f
  plan: human; refrigerate(1h)
- span: [260, 340]
  sha: fa3b2e9eff
  plan: human
- span: [344, 409]
  sha: db54c57cc0
  plan: human
- span: [413, 460]
  sha: 0b87b44e78
  plan: human
- span: [464, 510]
  sha: 53b5d510a2
  plan: human
- span: [514, 572]
  sha: 9f006a5eb2
  plan: human
- span: [577, 618]
  sha: b064660858
  plan: human
- span: [623, 711]
  sha: 93965d2c86
  plan: mix
- span: [716, 787]
  sha: 6696cddc0b
  plan: human; mix
