# One pick_and_place(object_name, receptacle) step of a plan.

# Object to pick (a name from /scene objects).
string object_name
# Receptacle to place it in (a name from /scene receptacles).
string receptacle
