risec: dev/164_Famous_Caramel_Cookie_Bars
title: Famous Caramel Cookie Bars
ingredients:
- shortbread cookies
- caramel
- water
- chocolate
sentences:
- span: [3, 54]
  sha: bc1f430237
  plan: pour(shortbread_cookies)
- span: [58, 144]
  sha: 024ff3a1d4
  plan: human; mix
- span: [148, 194]
  sha: c119509dcd
  plan: sprinkle(caramel)
- span: [198, 249]
  sha: 4b47371349
  plan: refrigerate
- span: [253, 298]
  sha: d4b5f264ef
  plan: grease
- span: [302, 358]
  sha: a6aa6290b6
  plan: human
- span: [362, 456]
  sha: 3aea833f37
  plan: human
- span: [460, 543]
  sha: da7f11fad5
  plan: scrape; human
