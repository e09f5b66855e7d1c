# WDT map file (docs/formats.md).
wdt_map: 1
name: I
split: train
topology: corridor
generator_seed: 109
mesh: I.obj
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
start: {x: 22.125, y: 10.125, heading_deg: 180.000}
targets:
  - {id: 1, x: 2.875, y: 19.375, category: candidate}
  - {id: 2, x: 2.875, y: 2.875, category: candidate}
  - {id: 3, x: 11.375, y: 1.375, category: candidate}
  - {id: 4, x: 16.875, y: 18.375, category: candidate}
  - {id: 5, x: 19.625, y: 1.625, category: candidate}
  - {id: 6, x: 9.375, y: 8.375, category: candidate}
  - {id: 7, x: 7.625, y: 16.125, category: candidate}
  - {id: 8, x: 1.875, y: 10.375, category: candidate}
  - {id: 9, x: 16.125, y: 6.875, category: candidate}
  - {id: 10, x: 23.625, y: 16.375, category: candidate}
