risec: dev/179_Chunky_Pizza_Dip
title: Chunky Pizza Dip
ingredients:
- oil
- garlic
- tomatoes
- tomato paste
- basil
- oregano
sentences:
- span: [3, 103]
  sha: e167aa30a5
  plan: human
- span: [107, 172]
  sha: ff158dcb32
  plan: pour(tomatoes); pour(tomato_paste); pour(basil); pour(oregano); human
- span: [176, 253]
  sha: 215605368f
  plan: human
- span: [257, 278]
  sha: 80e4df04ee
  plan: cool; refrigerate
