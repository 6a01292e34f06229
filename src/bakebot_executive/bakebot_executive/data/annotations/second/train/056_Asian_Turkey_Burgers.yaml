risec: train/056_Asian_Turkey_Burgers
title: Asian Turkey Burgers
ingredients:
- turkey
sentences:
- span: [3, 50]
  sha: 0b4ae8131b
  plan: ''
  reason: adds nothing
- span: [54, 110]
  sha: 304fd2efd3
  plan: pour(turkey); mix
- span: [114, 138]
  sha: 07d26ab17c
  plan: human
- span: [142, 225]
  sha: 898043ff92
  plan: human
