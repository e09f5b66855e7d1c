# WDT map file (docs/formats.md).
wdt_map: 1
name: H
split: train
topology: hall
generator_seed: 108
mesh: H.obj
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
start: {x: 12.375, y: 7.375, heading_deg: 90.000}
targets:
  - {id: 1, x: 23.125, y: 14.125, category: candidate}
  - {id: 2, x: 1.875, y: 15.375, category: candidate}
  - {id: 3, x: 14.125, y: 16.625, category: candidate}
  - {id: 4, x: 21.875, y: 4.375, category: candidate}
  - {id: 5, x: 1.375, y: 3.625, category: candidate}
  - {id: 6, x: 8.375, y: 13.125, category: candidate}
  - {id: 7, x: 9.625, y: 20.375, category: candidate}
  - {id: 8, x: 6.125, y: 7.625, category: candidate}
  - {id: 9, x: 15.375, y: 11.625, category: candidate}
  - {id: 10, x: 20.875, y: 20.625, category: candidate}
