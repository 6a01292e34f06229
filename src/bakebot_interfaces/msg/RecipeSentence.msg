# One instruction sentence with its character span.
uint32 index
uint32 step_index
string text
int32 start
int32 end
