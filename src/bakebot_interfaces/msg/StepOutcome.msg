# How one step of a recipe ended.
string SUCCEEDED=succeeded
string HUMAN_DONE=human_done
string SKIPPED=skipped
string FAILED=failed
string ABORTED=aborted
string CANCELED=canceled

uint32 step_index
string sentence
string primitive
ActionParameter[] parameters
string outcome
string detail
uint32 attempts
