risec: train/054_Buttermilk_Shake
title: Buttermilk Shake
ingredients:
- buttermilk
sentences:
- span: [3, 48]
  sha: 0b31cec9c7
  plan: pour(buttermilk)
- span: [52, 91]
  sha: cc5d652c44
  plan: human; mix
- span: [95, 113]
  sha: 9d834668ff
  plan: human
