risec: train/022_Artichoke_and_Sun_dried_Tomato_Chicken
title: Artichoke and Sun dried Tomato Chicken
ingredients:
- chicken
- salt
- pepper
- oil
- tomatoes
- pesto
- artichokes
sentences:
- span: [3, 61]
  sha: 65f7903ae5
  plan: sprinkle(salt); sprinkle(pepper)
- span: [65, 115]
  sha: 3f7e1092ac
  plan: human
- span: [119, 183]
  sha: 98264c140c
  plan: pour(chicken); human
- span: [187, 226]
  sha: ac0703ca76
  plan: human
- span: [230, 346]
  sha: 2caead5fc4
  plan: pour(tomatoes); human; mix; human
- span: [350, 406]
  sha: cdd9166e68
  plan: pour(pesto); pour(artichokes); mix
- span: [410, 443]
  sha: b7dbf2f361
  plan: human
- span: [447, 510]
  sha: 2b32fb3be5
  plan: human
