# WDT map file (docs/formats.md).
wdt_map: 1
name: N
split: train
topology: offices
generator_seed: 114
mesh: N.obj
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
start: {x: 6.125, y: 20.125, heading_deg: -90.000}
targets:
  - {id: 1, x: 19.125, y: 1.875, category: candidate}
  - {id: 2, x: 3.875, y: 5.625, category: candidate}
  - {id: 3, x: 16.125, y: 15.375, category: candidate}
  - {id: 4, x: 10.625, y: 12.625, category: candidate}
  - {id: 5, x: 16.125, y: 22.375, category: candidate}
  - {id: 6, x: 3.875, y: 11.625, category: candidate}
  - {id: 7, x: 9.625, y: 2.375, category: candidate}
  - {id: 8, x: 14.125, y: 8.875, category: candidate}
  - {id: 9, x: 2.125, y: 18.125, category: candidate}
  - {id: 10, x: 19.375, y: 18.625, category: candidate}
