# WDT map file (docs/formats.md).
wdt_map: 1
name: D
split: train
topology: hall
generator_seed: 104
mesh: D.obj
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
start: {x: 11.625, y: 8.125, heading_deg: 180.000}
targets:
  - {id: 1, x: 4.875, y: 21.625, category: candidate}
  - {id: 2, x: 16.625, y: 18.875, category: candidate}
  - {id: 3, x: 0.875, y: 11.875, category: candidate}
  - {id: 4, x: 19.375, y: 2.875, category: candidate}
  - {id: 5, x: 6.875, y: 0.875, category: candidate}
  - {id: 6, x: 11.375, y: 15.375, category: candidate}
  - {id: 7, x: 5.125, y: 15.875, category: candidate}
  - {id: 8, x: 19.875, y: 9.875, category: candidate}
  - {id: 9, x: 13.625, y: 1.625, category: candidate}
  - {id: 10, x: 0.875, y: 18.625, category: candidate}
