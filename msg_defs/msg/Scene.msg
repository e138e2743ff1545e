# What the executor's world holds: the objects to tidy and the receptacles it may use.
# Published by the executor (reliable, transient local, depth 1) on /scene.

# Stamp of the observation; frame_id names the world ("sim" for the PyBullet world).
std_msgs/Header header
# Names of every object in the world, in a stable order.
string[] objects
# Names of every receptacle in the world, in a stable order.
string[] receptacles
# Receptacle each object rests in now, parallel to `objects`; "" where it is not in one.
string[] object_locations
