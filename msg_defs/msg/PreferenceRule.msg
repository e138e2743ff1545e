# One effective rule of the user's preference, as the semantic gate read it: where a group of
# objects goes, or must not go. Carried in Preference.rules so no consumer reads text again.

# The preference revision whose accepted text stated the rule (0: the summary).
uint32 revision
# That accepted text, as the user gave it.
string text
# The words of the text the rule was read from, after the speech and chat front end
# (fillers, self-corrections and chit-chat set aside).
string span
# The objects or categories the rule is about ("toy cars", "books"); a later rule about some
# of them leaves only the others here.
string[] items
# The receptacle: the scene's name where one matches, else the phrase as said.
string receptacle
# "at" (in/on/at), "under", "near", "behind", "front" or "above".
string relation
# True: the items must not go in the receptacle.
bool negated
