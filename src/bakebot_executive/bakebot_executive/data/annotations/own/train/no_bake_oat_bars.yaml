title: Chilled Oat Bars
ingredients:
  - "2 cups rolled oats"
  - "1/2 cup peanut butter"
  - "1/3 cup honey"
  - "1/2 cup chocolate chips"
sentences:
  - {text: "Line a square pan with baking paper.", plan: "grease"}
  - {text: "Stir the oats, peanut butter and honey together until well coated.", plan: "pour(rolled_oats); pour(peanut_butter); pour(honey); mix"}
  - {text: "Fold in the chocolate chips.", plan: "pour(chocolate_chips); mix"}
  - {text: "Press the mixture firmly into the pan.", plan: "scrape"}
  - {text: "Refrigerate for 2 hours until firm.", plan: "refrigerate(2h)"}
  - {text: "Cut into bars.", plan: "human"}
