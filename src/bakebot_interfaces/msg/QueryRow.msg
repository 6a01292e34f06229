# One row of a SPARQL SELECT result, values in column order (N3 text).
string[] values
