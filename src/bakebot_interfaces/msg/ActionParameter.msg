# One motion/action parameter from the Actionable Knowledge Graph, with its unit (REP-103).
string name          # e.g. "pouring_angle_max", "tool", "repetitions"
string value         # textual value (always set)
bool has_numeric
float64 numeric_value
string unit          # "rad", "s", "m", "degC", "1" (dimensionless) or "" for symbols
string source        # where it came from: AKG IRI, "recipe" (parsed text) or "default"
