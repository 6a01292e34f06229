"""Recipe text to instruction verbs with arguments (spaCy), published as ParsedRecipe."""
