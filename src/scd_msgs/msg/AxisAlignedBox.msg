# An axis-aligned box in the frame of the message that holds it [m].
geometry_msgs/Point min
geometry_msgs/Point max
