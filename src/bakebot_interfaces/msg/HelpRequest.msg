# A step the robot cannot do itself: a person is asked to do it (or skip/abort).
std_msgs/Header header
string request_id
string recipe_id
uint32 step_index
string sentence
string verb
string question        # the text shown and spoken
string reason          # why the robot cannot do it
float64 timeout_s      # after this the executive applies its configured default
