risec: train/101_Canadian_Cedar_Planked_Salmon
title: Canadian Cedar Planked Salmon
ingredients:
- salt
- salmon
- olive oil
- red onion
- lemon
- black peppercorns
sentences:
- span: [3, 43]
  sha: b6f62a0878
  plan: human
- span: [47, 89]
  sha: 3c614f8d34
  plan: wait(12h)
- span: [93, 132]
  sha: da980a86ad
  plan: human
- span: [136, 201]
  sha: fd8250fd41
  plan: human; sprinkle(salt)
- span: [205, 258]
  sha: fd90cf9c9a
  plan: human
- span: [262, 303]
  sha: 6447caf6b6
  plan: human
- span: [307, 340]
  sha: 29dbb91426
  plan: human
- span: [344, 365]
  sha: 8c60bf64b3
  plan: human
- span: [369, 431]
  sha: 843d0c4cda
  plan: sprinkle(red_onion); sprinkle(lemon); sprinkle(black_peppercorns)
- span: [436, 522]
  sha: c52dd8da99
  plan: human
