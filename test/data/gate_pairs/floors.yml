# Floors of the gate pair sets in this folder, all in one table (test/test_gate_pair_sets.py).
# overall, by_kind, by_style: the gate's accuracy on the set, overall, per kind and per style,
# must reach the floor. Each floor is what the gate scored when it was set, rounded down to a
# step of 0.05 (a comment gives the figure where the two differ), and never under the goals the
# earlier tests asserted: 0.95 overall and 0.75 for every kind.
# beats_baseline_by: the gate's accuracy must exceed raw MiniLM cosine at 0.95 by more than
# this (the margins the earlier tests asserted).
# Raise a floor when the gate improves on a set; lowering one needs a reason in the commit.
set_a.yml:
  overall: 1.0
  beats_baseline_by: 0.2  # 0.491 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 1.0
    swapped_roles: 1.0
    synonym: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    written: 1.0
set_b.yml:
  overall: 1.0
  beats_baseline_by: 0.2  # 0.489 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 1.0
    swapped_roles: 1.0
    synonym: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    written: 1.0
set_c.yml:
  overall: 1.0
  beats_baseline_by: 0.2  # 0.526 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 1.0
    swapped_roles: 1.0
    synonym: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    written: 1.0
set_d.yml:
  overall: 0.95  # 0.970 when set
  beats_baseline_by: 0.2  # 0.485 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 0.75
    swapped_roles: 1.0
    synonym: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    written: 0.95  # 0.970 when set
set_e.yml:
  overall: 1.0
  beats_baseline_by: 0.2  # 0.722 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 1.0
    swapped_roles: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    polite: 1.0
    terse: 1.0
    written: 1.0
set_f.yml:
  overall: 1.0
  beats_baseline_by: 0.2  # 0.488 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 1.0
    swapped_roles: 1.0
    synonym: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    chatty: 1.0
    regional: 1.0
    written: 1.0
set_g.yml:
  overall: 1.0
  beats_baseline_by: 0.2  # 0.500 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 1.0
    swapped_roles: 1.0
    synonym: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    chatty: 1.0
    regional: 1.0
    written: 1.0
set_h.yml:
  overall: 1.0
  beats_baseline_by: 0.2  # 0.625 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 1.0
    swapped_roles: 1.0
    synonym: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    chatty: 1.0
    regional: 1.0
    written: 1.0
set_i.yml:
  overall: 0.95  # 0.965 when set
  beats_baseline_by: 0.3  # 0.596 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 0.75  # 0.778 when set
    swapped_roles: 1.0
    synonym: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    chatty: 1.0
    regional: 1.0
    terse: 1.0
    written: 0.9  # 0.920 when set
set_j.yml:
  overall: 1.0
  beats_baseline_by: 0.3  # 0.682 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 1.0
    swapped_roles: 1.0
    synonym: 1.0
    unrelated: 1.0
    word_order: 1.0
  by_style:
    chat: 1.0
    chatty: 1.0
    regional: 1.0
    terse: 1.0
    written: 1.0
# Sets K and L were written (blind to the code) for the speech and chat front end of the
# language issue, run once before any change for them (first runs in their headers: 0.789 and
# 0.634), then used to develop planner_pkg/core/language. They do not meet the goals yet:
# `goal_met: false` lets their floors sit under the goals, which test_gate_pair_sets reports.
set_k.yml:
  goal_met: false  # spoken: 0.873 when set, 0.930 after the second front-end round; misses are object synonyms and references
  overall: 0.9  # 0.930 when raised
  beats_baseline_by: 0.4  # 0.479 when raised
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 0.85  # 0.875 when raised
    restatement: 0.8
    swapped_roles: 1.0
    synonym: 0.65  # 0.667 when set
    unrelated: 1.0
    word_order: 1.0
  by_style:
    spoken: 0.9  # 0.930 when raised
set_l.yml:
  overall: 0.95  # 0.972 when set
  beats_baseline_by: 0.3  # 0.563 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 0.85  # 0.857 when set
    restatement: 1.0
    swapped_roles: 1.0
    synonym: 0.8  # 0.833 when set
    unrelated: 1.0
    word_order: 1.0
  by_style:
    chat: 0.95  # 0.972 when set
set_m.yml:
  goal_met: false  # held-out spoken and chat: 0.812 first run, 0.824 second; misses are restatements, synonyms, word order
  overall: 0.85  # 0.824 when set, 0.871 when raised (references with their receptacle, run-on lists)
  beats_baseline_by: 0.3  # 0.329 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 0.9
    filler: 0.85  # 0.857 when set
    negation: 1.0
    paraphrase: 0.85  # 0.875 when set
    restatement: 0.5
    swapped_roles: 1.0
    synonym: 0.6  # 0.625 when set
    unrelated: 1.0
    word_order: 0.6  # 0.625 when set
  by_style:
    chat: 0.75  # 0.786 when set
    spoken: 0.85  # 0.860 when set
set_n.yml:
  goal_met: false  # held-out spoken, chat and written: 0.838 first full run; misses are object synonyms, restatements, word order, references
  overall: 0.9  # 0.838 when set, 0.863 after the 'actually' repair, 0.925 when raised
  beats_baseline_by: 0.4  # 0.438 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 0.7  # 0.714 when set
    negation: 1.0
    paraphrase: 0.75  # 0.778 when set
    restatement: 0.75
    swapped_roles: 1.0
    synonym: 0.35  # 0.375 when set
    unrelated: 1.0
    word_order: 0.75
  by_style:
    chat: 0.85  # 0.867 when set
    polite: 1.0
    spoken: 0.75  # 0.767 when set
    terse: 0.8
    written: 0.85  # 0.889 when set
set_o.yml:
  goal_met: false  # held-out spoken and chat: 0.783 first run, 0.800 second; misses are object synonyms, fillers and sign-offs, paraphrases with references
  overall: 0.9  # 0.917 when raised
  beats_baseline_by: 0.3
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 0.4
    negation: 1.0
    paraphrase: 0.5
    restatement: 0.75
    swapped_roles: 1.0
    synonym: 0.2
    unrelated: 1.0
    word_order: 1.0
  by_style:
    chat: 0.8  # 0.833 when set
    spoken: 0.75  # 0.767 when set
set_p.yml:
  goal_met: false  # held-out written, spoken and chat: 0.833 first run, 0.861 with the one shared reader; misses are object synonyms, paraphrases, restatements
  overall: 0.85  # 0.861 when set
  beats_baseline_by: 0.4  # 0.403 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 1.0
    restatement: 0.55  # 0.556 when set
    swapped_roles: 1.0
    synonym: 0.3  # 0.333 when set
    unrelated: 1.0
    word_order: 1.0
  by_style:
    chat: 0.8  # 0.833 when set
    polite: 1.0
    spoken: 0.85  # 0.875 when set
    terse: 0.7  # 0.714 when set
    written: 0.85  # 0.889 when set
set_q.yml:
  goal_met: false  # held-out written, spoken and chat: 0.818 first and second run, 0.833 with the one shared reader; misses are object synonyms, paraphrases, restatements
  overall: 0.8  # 0.833 when set
  beats_baseline_by: 0.35  # 0.363 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 0.65  # 0.667 when set
    restatement: 0.65  # 0.667 when set
    swapped_roles: 1.0
    synonym: 0.3  # 0.333 when set
    unrelated: 1.0
    word_order: 0.8  # 0.833 when set
  by_style:
    chat: 0.9  # 0.909 when set
    polite: 0.65  # 0.667 when set
    spoken: 0.75  # 0.773 when set
    terse: 0.85  # 0.857 when set
    written: 0.85  # 0.889 when set
set_r.yml:
  goal_met: false  # held-out written, spoken and chat: 0.818 first run (178d202) and at d696861, 0.803 with the one shared reader (2 more pairs read then: see the commit); misses are object synonyms (8 of 9 missed), paraphrases and restatements
  overall: 0.8  # 0.803 when set
  beats_baseline_by: 0.3  # 0.318 when set
  by_kind:
    added_detail: 1.0
    different_object: 1.0
    different_receptacle: 1.0
    filler: 1.0
    negation: 1.0
    paraphrase: 0.65  # 0.667 when set
    restatement: 0.5
    swapped_roles: 1.0
    synonym: 0.1  # 0.111 when set
    unrelated: 1.0
    word_order: 1.0
  by_style:
    chat: 0.8  # 0.818 when set
    polite: 0.8  # 0.833 when set
    spoken: 0.8  # 0.818 when set
    terse: 0.7  # 0.714 when set
    written: 0.75  # 0.778 when set
