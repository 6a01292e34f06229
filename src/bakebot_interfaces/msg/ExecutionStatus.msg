# State of the executive, published on /bakebot/status.
string IDLE=idle
string PARSING=parsing
string PLANNING=planning
string RUNNING=running
string WAITING_FOR_HELP=waiting_for_help
string DONE=done
string DONE_WITH_DEVIATIONS=done_with_deviations   # ran to the end, but a sentence was not executed or an ingredient never reached the dish
string FAILED=failed
string CANCELED=canceled
string ERROR=error
string PAUSED=paused      # a node the recipe needs (bridge, reasoner, parser) is gone; resumes when back

std_msgs/Header header
string recipe_id
string state
uint32 step_index
uint32 step_total
string sentence
string primitive
ActionParameter[] parameters
string message
string bag_path
