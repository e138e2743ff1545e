# Default demo scene: a living-room coffee table with toys, fruit, books and two tricky shapes
# (a toy airplane and an apple), and four receptacles around the Panda.  The shelf is the
# largest: in the demo it ends up holding the books and all the toys (six objects).
# Units: metres and radians in the robot frame (base at the origin of the table top, facing +x).
# Objects: shape box (size x y z) | cylinder (radius height) | sphere (radius) |
#          compound (scale) with template airplane | banana | car.
# Receptacles: kind tray | box | bin | shelf; inner = inner size (radial, along the arc);
#          wall = wall height; floor = floor height above the table.
# A file without any positions is laid out automatically (see sim_bridge.spec.layout).
name: living_room
objects:
- name: toy airplane
  shape: compound
  size: [1.0]
  colour: [0.1, 0.45, 0.9, 1.0]
  mass: 0.08
  position: [0.361, 0.08]
  yaw: 0.251
  template: airplane
  friction: 1.0
- name: apple
  shape: sphere
  size: [0.03]
  colour: [0.85, 0.1, 0.1, 1.0]
  mass: 0.12
  position: [0.361, -0.08]
  yaw: -0.178
  friction: 1.0
- name: banana
  shape: compound
  size: [1.0]
  colour: [0.95, 0.85, 0.1, 1.0]
  mass: 0.08
  position: [0.635, -0.076]
  yaw: -0.201
  template: banana
  friction: 1.0
- name: orange
  shape: sphere
  size: [0.03]
  colour: [1.0, 0.55, 0.0, 1.0]
  mass: 0.12
  position: [0.635, 0.076]
  yaw: 0.408
  friction: 1.0
- name: toy car
  shape: compound
  size: [1.0]
  colour: [0.6, 0.2, 0.8, 1.0]
  mass: 0.08
  position: [0.505, 0.0]
  yaw: -0.214
  template: car
  friction: 1.0
- name: Lego brick
  shape: box
  size: [0.05, 0.045, 0.05]
  colour: [0.2, 0.75, 0.25, 1.0]
  mass: 0.1
  position: [0.294, -0.225]
  yaw: -0.933
  friction: 1.0
- name: book
  shape: box
  size: [0.13, 0.055, 0.025]
  colour: [0.15, 0.15, 0.55, 1.0]
  mass: 0.15
  position: [0.294, 0.225]
  yaw: 0.995
  friction: 1.0
- name: magazine
  shape: box
  size: [0.13, 0.055, 0.025]
  colour: [0.9, 0.3, 0.6, 1.0]
  mass: 0.15
  position: [0.171, 0.328]
  yaw: 1.003
  friction: 1.0
- name: water bottle
  shape: cylinder
  size: [0.024, 0.1]
  colour: [0.05, 0.75, 0.75, 1.0]
  mass: 0.12
  position: [0.171, -0.328]
  yaw: -1.479
  friction: 1.0
- name: tennis ball
  shape: sphere
  size: [0.03]
  colour: [0.75, 0.95, 0.2, 1.0]
  mass: 0.12
  position: [0.016, -0.37]
  yaw: -1.305
  friction: 1.0
receptacles:
- name: storage box
  kind: box
  colour: [0.55, 0.4, 0.25, 1.0]
  position: [-0.233, -0.564]
  yaw: -1.963
  inner: [0.28, 0.4]
  wall: 0.06
  floor: 0.0
  capacity: 0
- name: shelf
  kind: shelf
  colour: [0.3, 0.35, 0.45, 1.0]
  position: [0.484, -0.372]
  yaw: -0.654
  inner: [0.28, 0.46]
  wall: 0.015
  floor: 0.1
  capacity: 0
- name: fruit bowl
  kind: tray
  colour: [0.4, 0.55, 0.4, 1.0]
  position: [0.484, 0.371]
  yaw: 0.654
  inner: [0.28, 0.4]
  wall: 0.025
  floor: 0.0
  capacity: 0
- name: recycling bin
  kind: bin
  colour: [0.65, 0.55, 0.45, 1.0]
  position: [-0.233, 0.564]
  yaw: 1.963
  inner: [0.28, 0.38]
  wall: 0.08
  floor: 0.0
  capacity: 0
