# The inferred action sequence of one instruction sentence.
uint32 index
string text
int32 start
int32 end
PlannedAction[] actions
