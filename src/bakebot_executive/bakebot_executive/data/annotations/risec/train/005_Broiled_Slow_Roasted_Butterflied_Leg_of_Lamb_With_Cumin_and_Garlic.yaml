risec: train/005_Broiled_Slow_Roasted_Butterflied_Leg_of_Lamb_With_Cumin_and_Garlic
title: Broiled Slow Roasted Butterflied Leg of Lamb With Cumin and Garlic
ingredients:
- oil
- garlic
- salt
- pepper
- cumin
- oregano
- lamb
- lemon juice
- herbs
sentences:
- span: [3, 155]
  sha: 1ed4c15f9b
  plan: pour(oil); pour(garlic); pour(salt); pour(pepper); pour(cumin); pour(oregano); mix; human; wait(1h)
- span: [159, 294]
  sha: f0e4bb9302
  plan: human
- span: [298, 379]
  sha: 562123f48f
  plan: pour(lamb)
- span: [383, 450]
  sha: 04ac39ebc2
  plan: human
- span: [454, 549]
  sha: 5f032c211f
  plan: human
- span: [553, 621]
  sha: 32b9f5cd29
  plan: human; wait(10m)
- span: [625, 650]
  sha: '4600847471'
  plan: preheat(325F)
- span: [654, 740]
  sha: be0dc6bf62
  plan: human
- span: [744, 839]
  sha: 1c4905ecf8
  plan: bake(50m)
- span: [844, 886]
  sha: fd68531403
  plan: human
- span: [891, 975]
  sha: 5a3615d536
  plan: human
- span: [980, 1072]
  sha: 1d822f9fbc
  plan: human; sprinkle(herbs)
- span: [1077, 1123]
  sha: 2162e0db37
  plan: human
- span: [1128, 1193]
  sha: 9eabbb40bc
  plan: human
