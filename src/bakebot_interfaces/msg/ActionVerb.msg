# One instruction verb of a recipe, in text order.
string recipe_id
uint32 index           # position among all verbs of the recipe
uint32 sentence_index
uint32 step_index
string surface         # as written, e.g. "Preheat"
string lemma           # normalized: lowercase, spell-checked, lemmatized, prefix-trimmed ("heat")
string lemma_untrimmed # lemma before prefix trimming ("preheat")
string particle        # "in" of "add in", "aside" of "set aside"
int32 start            # character offsets into ParsedRecipe.text
int32 end
bool negated            # an instruction NOT to do it ("do not overmix")
ActionArgument[] arguments
