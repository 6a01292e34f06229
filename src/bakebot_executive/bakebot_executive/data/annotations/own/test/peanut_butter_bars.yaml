title: No-Bake Peanut Butter Bars
ingredients:
  - "1 cup peanut butter"
  - "1/2 cup honey"
  - "2 cups rolled oats"
  - "1/2 cup raisins"
sentences:
  - {text: "Line an 8-inch pan with parchment paper.", plan: "grease"}
  - {text: "Mix the peanut butter and honey in a bowl until smooth.", plan: "pour(peanut_butter); pour(honey); mix"}
  - {text: "Stir in the oats and raisins.", plan: "pour(rolled_oats); pour(raisins); mix"}
  - {text: "Press the mixture evenly into the lined pan.", plan: "scrape"}
  - {text: "Chill for 1 hour.", plan: "refrigerate(1h)"}
  - {text: "Cut into squares.", plan: "human"}
