# One inferred action of a sentence (BakeBot plan inference), e.g. pour(butter, mixing_bowl).
string primitive          # pour | mix | scrape | preheat | bake | cut | ... | human
ActionParameter[] args    # the action's arguments (ingredient, destination, temperature_c, duration_s, ...)
string akg_core           # the AKG action core of the verb it came from, "" if none
int32 verb_index          # index into ParsedRecipe.verbs, -1 if inferred without a verb
