# The parser's view of one recipe text published on /recipe/text.
std_msgs/Header header
string recipe_id
string text              # the input text the offsets refer to
bool ok                  # false when the input was refused
string error             # why, when ok is false
string[] ingredients     # ingredient lines when the text has an ingredient section
string[] ingredient_names  # the ingredient names of those lines ("butter", "brown sugar")
RecipeSentence[] sentences
ActionVerb[] verbs
float64 parse_time_s
