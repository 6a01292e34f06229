"""BakeBot plan inference, the baking-primitive state machine and the human-help fallback."""
