risec: train/021_Cupids_Cookies
title: Cupids Cookies
ingredients:
- butter
- white sugar
- egg
- vanilla
- flour
- salt
- oats
- peppermint extract
- food color
- chocolate bar
sentences:
- span: [3, 95]
  sha: ba159b47b3
  plan: pour(butter); pour(white_sugar); mix
- span: [99, 124]
  sha: 25e7c03f03
  plan: pour(egg); pour(vanilla); mix
- span: [128, 157]
  sha: c9a2705e94
  plan: pour(flour); pour(salt); mix
- span: [161, 197]
  sha: 2799e3a9ee
  plan: mix
- span: [201, 214]
  sha: 95e864f947
  plan: pour(oats); mix
- span: [218, 239]
  sha: a623fbd809
  plan: human
- span: [243, 313]
  sha: eeab83799d
  plan: pour(peppermint_extract); pour(food_color)
- span: [317, 341]
  sha: 8f0a23aff6
  plan: refrigerate()
- span: [345, 391]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [396, 501]
  sha: 145494e5af
  plan: human
- span: [506, 622]
  sha: ff496dc62e
  plan: human
- span: [627, 666]
  sha: 98f9d9efb6
  plan: scrape
- span: [671, 719]
  sha: a6595082c4
  plan: bake(10m)
- span: [724, 825]
  sha: d1d271d807
  plan: sprinkle(chocolate_bar)
- span: [830, 883]
  sha: 2da212cd86
  plan: human
- span: [888, 913]
  sha: 97a1765d25
  plan: human; cool
