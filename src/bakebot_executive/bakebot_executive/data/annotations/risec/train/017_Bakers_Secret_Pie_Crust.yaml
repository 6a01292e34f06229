risec: train/017_Bakers_Secret_Pie_Crust
title: Bakers Secret Pie Crust
ingredients:
- butter
- shortening
- cake flour
- all-purpose flour
- sugar
- salt
- baking powder
- egg yolk
- vinegar
- ice cubes
- water
sentences:
- span: [3, 85]
  sha: ce0632874b
  plan: refrigerate(20m)
- span: [89, 192]
  sha: 36e0057d32
  plan: pour(cake_flour); pour(all-purpose_flour); pour(sugar); pour(salt); pour(baking_powder)
- span: [196, 227]
  sha: ba01541a6e
  plan: mix
- span: [231, 371]
  sha: 9a2dfa9ba9
  plan: pour(butter); pour(shortening); mix
- span: [375, 410]
  sha: 7d49465299
  plan: human
- span: [414, 545]
  sha: 2636228c1d
  plan: mix
- span: [549, 628]
  sha: c7fa343166
  plan: pour(egg_yolk); pour(vinegar); mix; pour(ice_cubes); pour(water)
- span: [632, 675]
  sha: aee3373036
  plan: refrigerate(3m)
- span: [679, 759]
  sha: 85492885bc
  plan: human
- span: [764, 889]
  sha: 1eccf67ef9
  plan: mix
- span: [894, 974]
  sha: 531d19e1fd
  plan: ''
  reason: note
- span: [979, 1070]
  sha: 2374b7af46
  plan: human; refrigerate()
- span: [1075, 1113]
  sha: a11a5faeee
  plan: human
