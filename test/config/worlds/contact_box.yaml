# A box 1 m tall under the drone, for the contact tests.
shapes:
  - {type: box, size: [4, 4, 1], position: [0, 0, 0.5]}
