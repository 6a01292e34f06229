risec: dev/175_Cornbread_Dressing_I
title: Cornbread Dressing I
ingredients:
- biscuits
- cornbread
- onion
- celery
- margarine
- chicken broth
- salt
- pepper
- sausage
- eggs
- sage
sentences:
- span: [3, 117]
  sha: 339b45ecd4
  plan: human
- span: [121, 138]
  sha: aec46ac289
  plan: cool; human
- span: [142, 188]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [192, 259]
  sha: 0b65834b32
  plan: pour(onion); pour(celery); pour(margarine); pour(chicken_broth); mix
- span: [263, 310]
  sha: dbaefb3e6c
  plan: human
- span: [314, 446]
  sha: 59c399e208
  plan: pour(cornbread); pour(biscuits); pour(salt); pour(pepper); pour(sausage); pour(eggs); pour(sage); mix
- span: [450, 520]
  sha: db6a21036e
  plan: mix
- span: [524, 572]
  sha: 28e6d6621c
  plan: bake(30m)
