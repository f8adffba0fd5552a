# The controllers library. It links only the signal types and Eigen: no plant, no engine, so a
# controller can only see the sensed state it is given.
