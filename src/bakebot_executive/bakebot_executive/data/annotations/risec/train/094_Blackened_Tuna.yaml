risec: train/094_Blackened_Tuna
title: Blackened Tuna
ingredients:
- tuna
- cajun seasoning
- oil
- butter
sentences:
- span: [3, 45]
  sha: 4c0d4095f3
  plan: human
- span: [49, 103]
  sha: 7f2c528f13
  plan: human
- span: [107, 155]
  sha: fcaa0369a1
  plan: pour(tuna)
- span: [159, 215]
  sha: 510cc3eb62
  plan: human
- span: [219, 284]
  sha: f2e455c0c6
  plan: human
