# One rule of the user's preference, as the semantic gate read it: where a group of objects
# goes, or must not go. Carried in Preference.rules so no consumer reads text again (the
# offline planner plans from them).

# The preference revision whose accepted text stated the rule (0: the summary).
uint32 revision
# That accepted text, as the user gave it.
string text
# The words of the text the rule was read from, after the speech and chat front end
# (fillers, self-corrections and chit-chat set aside).
string span
# The objects or categories the rule is about ("toy cars", "books"); for scope "swap", the
# two object groups that change places when the text names them ("the mugs and the glasses").
string[] items
# The receptacle: the scene's name where one matches, else the phrase as said.
string receptacle
# "at" (in/on/at), "under", "near", "behind", "front" or "above".
string relation
# True: the items must not go in the receptacle.
bool negated
# Which objects it covers: "plain" (those items name), "other" ("the other toys": those no
# more specific rule takes), "else" ("everything else"), "non" ("anything that isn't a toy":
# all but items) or "swap".
string scope
# The category phrase as read ("balls and books"); items are its parts.
string category
# Objects the text named as examples of the category ("like the box cutter").
string[] examples
# Set instead of a receptacle when the text only refers to one: the category whose place it
# means ("where the plates go" -> "plates"); the receptacle is then empty.
string like
# False once later rules override it for every item it names; the rules in force are the
# effective preference. Earlier rules stay because later requests are read against them.
bool in_force
# For scope "swap": the two receptacles whose groups change places, when the text names them.
string[] receptacles
