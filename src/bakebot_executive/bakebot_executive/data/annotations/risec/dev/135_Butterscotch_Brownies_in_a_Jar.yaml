risec: dev/135_Butterscotch_Brownies_in_a_Jar
title: Butterscotch Brownies in a Jar
ingredients:
- brownie mix
- butter
- eggs
- vanilla extract
sentences:
- span: [3, 49]
  sha: 76eb6fe42a
  plan: preheat(375F)
- span: [53, 83]
  sha: 493ff14e20
  plan: grease
- span: [87, 161]
  sha: 8ade5f8726
  plan: pour(brownie_mix); mix
- span: [165, 268]
  sha: de8dbec8aa
  plan: pour(butter); pour(eggs); pour(vanilla_extract); mix
- span: [272, 313]
  sha: b7bde1100a
  plan: scrape
- span: [317, 337]
  sha: f20b4620dc
  plan: bake(25m)
- span: [341, 399]
  sha: cf06a3fec2
  plan: cool
