# An empty 6 m x 6 m room: the floor of the motion characterisation (thesis section 3.6, where
# the robot ran on an open floor under a camera). The robot starts at the centre, far from
# every wall. Marker 2 lies flat on the floor 30 cm to the robot's right, in the overhead
# camera's view and off the robot's path: it shows the camera where the floor is, as a user's
# rig does (README, "Motion characterisation"). No camera here sees the wall marker.
name: open-floor

walls:
  outline: [[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0]]
  height: 0.30

markers:
  - {name: far, id: 1, wall: 1, along: 3.0, height: 0.13}
  - {name: floor, id: 2, floor: [0.0, -0.30]}

lighting:
  # Even light from above, as under the thesis's overhead camera.
  ambient: 0.5
  background: 0.40
  lights:
    - {type: directional, direction: [0.1, 0.2, -1.0], intensity: 0.4}
