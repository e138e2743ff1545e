# Default example placements for the demo and bringup, for config/scenes/living_room.yaml.
# The examples are objects the user once put away (not in the scene): the summarizer
# generalises them into the first preference, and the planner places the scene's objects.
scene: living_room
receptacles: [storage box, shelf, fruit bowl, recycling bin]
examples:
  - [teddy bear, storage box]
  - [toy truck, storage box]
  - [soccer ball, shelf]
  - [baseball, shelf]
  - [pear, fruit bowl]
  - [grapes, fruit bowl]
  - [novel, shelf]
  - [newspaper, shelf]
  - [soda can, recycling bin]
  - [empty jar, recycling bin]

# The scripted user of `planner-demo`.
demo:
  # (1) After this many finished steps, restate the current preference in other words.
  #     `auto` rewords the live summary (clause order reversed, as a question), so the check
  #     holds whatever words the summariser chose; or write the sentence here.
  rephrase: auto
  rephrase_after_steps: 2
  # (2) After this many finished steps, a conflicting request: an object already placed by
  #     then must move. (Each receptacle of the scene holds about three objects.)
  request: Actually, old magazines go in the recycling bin.
  request_after_steps: 8
  # Where the final preference (the summary, then the request) wants each object, judged by a
  # person; a list accepts any of its receptacles (the preference does not decide it).
  expected_final:
    toy airplane: storage box
    toy car: storage box
    Lego brick: storage box
    tennis ball: shelf
    apple: fruit bowl
    banana: fruit bowl
    orange: fruit bowl
    book: shelf
    magazine: recycling bin
    water bottle: recycling bin
