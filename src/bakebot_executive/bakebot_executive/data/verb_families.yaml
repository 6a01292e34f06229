# What the robot's kitchen can do with each AKG action group, and the verbs whose reading differs
# from their group's.  A *family* is how a verb turns into plan items (see grounding.py):
#   pour      its ingredients go into the working vessel
#   mix       combining verb: pour its ingredients, then mix
#   scrape    the working vessel's contents go into the oven vessel
#   place     put something somewhere: into the oven vessel/working vessel (pour), into the oven (bake),
#             else a person does it
#   spread    spread/press: the batter into an empty oven vessel (scrape), a topping on food (human)
#   sprinkle  small amounts over the food
#   reserve   set aside: the working vessel goes to the table
#   remove    take out of the oven/pan: nothing for the robot after bake, else a person
#   preheat, bake, cool, refrigerate, wait, grease, drain, peel, core,
#   cut, slice, dice, halve, quarter, julienne   one plan item each
#   aux       helper verb ("let cool", "allow to stand"): the verb it governs acts
#   human     no robot primitive: a person does it
#   none      asks for nothing ("makes 24")

groups:
  Pouring: pour
  Pouring through: pour
  Draining: drain
  Sprinkling: sprinkle
  Cascading: pour
  Flowing: pour
  Splashing: pour
  Streaming: pour
  Spilling: pour
  Mixing: mix
  Stirring: mix
  Whisking: mix
  Beating: mix
  Folding: mix
  Blending: mix
  Adding: pour
  Pick and place: place
  Picking: remove
  Placing: place
  Scraping: scrape
  Heating: human
  Preheating: preheat
  Baking: bake
  Boiling: human
  Frying: human
  Grilling: human
  Microwaving: human
  Cooling: cool
  Refrigerating: refrigerate
  Freezing: refrigerate
  Thawing: human
  Cutting: cut
  Slicing: slice
  Dicing: dice
  Halving: halve
  Quartering: quarter
  Julienning: julienne
  Peeling: peel
  Coring: core
  Kneading: human
  Greasing: grease
  Rolling: human
  Flattening: human
  Soaking: wait
  Unpacking: human
  Spreading: spread
  Washing: human
  Shaping: human
  Preparing: human

# Verb lemmas (untrimmed, lowercase; "verb particle" for phrasal verbs) read differently from their
# AKG group, because the robot's kitchen does them differently (e.g. "combine" is Adding in the AKG,
# but in a recipe it mixes what it adds).
lemmas:
  combine: mix
  sift: pour
  sift together: mix
  cut in: mix
  chop: cut
  mince: cut
  divide: human
  separate: human
  line: grease
  spray: grease
  let: aux
  leave: aux
  scrape down: human
  rub in: mix
  work in: mix
  allow: aux
  stand: wait
  rest: wait
  rise: wait
  sit: wait
  wait: wait
  set aside: reserve
  reserve: reserve
  keep: human
  serve: human
  cover: human
  wrap: human
  seal: human
  stuff: human
  garnish: sprinkle
  top: sprinkle
  dot: sprinkle
  dust: sprinkle
  season: sprinkle
  drop: scrape
  spoon: scrape
  scoop: scrape
  ladle: scrape
  transfer: scrape
  fill: scrape
  press: spread
  pat: spread
  put: place
  arrange: place
  lay: place
  set: place
  return: place
  remove: remove
  take: remove
  turn: human
  flip: human
  discard: human
  store: human
  mash: human
  grate: human
  shred: human
  zest: human
  squeeze: human
  punch: human
  crush: human
  grind: human
  process: mix
  puree: mix
  toss: mix
  shake: mix
  soften: mix
  preheat: preheat
  heat: human
  make: none
  yield: none
  enjoy: none
  use: human
  repeat: human
  prepare: human
  melt: human
  cook: human
  brown: human
  toast: human
  roast: bake
  broil: human
  freeze: refrigerate
  chill: refrigerate
  refrigerate: refrigerate
  cool: cool
  drain: drain
  rinse: drain
  peel: peel
  pare: peel
  core: core
  pit: core
  seed: core
  cube: dice
  dice: dice
  slice: slice
  halve: halve
  quarter: quarter
  julienne: julienne
  cut: cut
  bake: bake
  pour: pour
  add: pour
  place: place
  spread: spread
  brush: human
  coat: human
  dip: human
  dredge: human
  roll: human
  shape: human
  form: human
  knead: human
  frost: human
  ice: human
  glaze: human
  decorate: human
  beat: mix
  whisk: mix
  stir: mix
  mix: mix
  blend: mix
  fold: mix
  cream: mix
  whip: mix
  grease: grease
  sprinkle: sprinkle
  scatter: sprinkle
  crumble: pour
  dissolve: mix
  pulse: mix
  invert: human
  spoon off: human
  skim: human
  strain: human
  drizzle: sprinkle
  layer: human
  rub: human
  score: human
  adjust: human
  continue: none
  begin: none
  start: none
  try: none
  be: none
  have: none
  need: none
  want: none
  like: none
  become: none
  remain: none
  look: none
