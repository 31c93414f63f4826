mapping:
  wall_max_thickness: 0.4
rooms:
  cell: 0.05
