"""The Actionable Knowledge Graph (RDF/Turtle) and the reasoner that maps verbs to action cores, groups and motion parameters."""
