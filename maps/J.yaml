# WDT map file (docs/formats.md).
wdt_map: 1
name: J
split: train
topology: offices
generator_seed: 110
mesh: J.obj
units: m
up_axis: z
materials:
  brick: brick
  ceiling_board: ceiling_board
  concrete: concrete
  glass: glass
  metal: metal
  plasterboard: plasterboard
  wood: wood
material_rules: {floor: concrete, ceiling: ceiling_board, wall: plasterboard}
floor_z: 0.000
grid: {cell: 0.250, robot_radius: 0.150, robot_height: 1.200, floor_clearance: 0.050}
radio: {tx_height: 1.500, rx_height: 1.000}
start: {x: 9.375, y: 6.625, heading_deg: 0.000}
targets:
  - {id: 1, x: 18.625, y: 17.625, category: candidate}
  - {id: 2, x: 2.125, y: 17.125, category: candidate}
  - {id: 3, x: 20.375, y: 4.375, category: candidate}
  - {id: 4, x: 1.375, y: 8.875, category: candidate}
  - {id: 5, x: 12.125, y: 19.375, category: candidate}
  - {id: 6, x: 20.875, y: 10.125, category: candidate}
  - {id: 7, x: 8.375, y: 14.125, category: candidate}
  - {id: 8, x: 14.125, y: 10.375, category: candidate}
  - {id: 9, x: 14.125, y: 2.375, category: candidate}
  - {id: 10, x: 5.375, y: 2.375, category: candidate}
