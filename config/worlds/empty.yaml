# No obstacles: the airframe's ground alone. The format: docs/worlds.md.
shapes: []
