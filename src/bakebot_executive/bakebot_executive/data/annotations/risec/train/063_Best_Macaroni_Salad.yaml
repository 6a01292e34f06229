risec: train/063_Best_Macaroni_Salad
title: Best Macaroni Salad
ingredients:
- pasta
- mayonnaise
- cucumber
- onion
- ham
- cheese
- oil
- vinegar
sentences:
- span: [3, 103]
  sha: 75179457e9
  plan: human; drain(pasta)
- span: [107, 167]
  sha: a52550cc52
  plan: pour(pasta); pour(mayonnaise); mix; mix
- span: [171, 211]
  sha: 1ae2db5a2b
  plan: pour(cucumber); pour(onion); pour(ham); pour(cheese); mix
- span: [215, 224]
  sha: b4540a6dea
  plan: mix
- span: [228, 270]
  sha: a6ec0f7a28
  plan: pour(oil); pour(vinegar); mix
- span: [274, 307]
  sha: f339f1d623
  plan: refrigerate(4h)
