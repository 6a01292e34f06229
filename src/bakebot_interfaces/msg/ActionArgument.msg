# One argument of an instruction verb, with its span in the recipe text.
string ROLE_OBJECT=object
string ROLE_DESTINATION=destination
string ROLE_SOURCE=source
string ROLE_TOOL=tool
string ROLE_DURATION=duration
string ROLE_TEMPERATURE=temperature
string ROLE_MANNER=manner
string ROLE_CONDITION=condition
string ROLE_QUANTITY=quantity

string role
string text          # surface text of the argument
int32 start          # character offset into ParsedRecipe.text, -1 if not from the text
int32 end            # exclusive character offset
bool has_value       # true when value/unit carry a normalized quantity
float64 value        # normalized value: seconds for durations, degrees Celsius for temperatures
string unit          # "s", "degC", ...
string[] resolved    # e.g. "dry ingredients" resolved against the ingredient list
