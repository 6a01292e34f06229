risec: train/095_Figs_with_Goat_Cheese_Pecans_and_Bacon
title: Figs with Goat Cheese Pecans and Bacon
ingredients:
- fig
- goat cheese
- pecans
- bacon
sentences:
- span: [3, 23]
  sha: 9f4fc12cce
  plan: human
- span: [27, 61]
  sha: b50bbe4cb3
  plan: human
- span: [65, 94]
  sha: 9417eb2249
  plan: human
- span: [98, 178]
  sha: 5bc001d510
  plan: human
- span: [182, 215]
  sha: 0be43fe0e3
  plan: pour(fig)
- span: [219, 323]
  sha: b4198e2262
  plan: human
