# WDT map file (docs/formats.md).
wdt_map: 1
name: R
split: test
topology: apartment
generator_seed: 203
mesh: R.obj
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
start: {x: 4.125, y: 13.125, heading_deg: 90.000}
targets:
  - {id: 1, x: 14.875, y: 1.875, category: candidate}
  - {id: 2, x: 16.625, y: 13.375, category: candidate}
  - {id: 3, x: 11.125, y: 21.125, category: candidate}
  - {id: 4, x: 18.625, y: 6.875, category: candidate}
  - {id: 5, x: 5.125, y: 4.375, category: candidate}
  - {id: 6, x: 1.625, y: 18.625, category: candidate}
  - {id: 7, x: 8.875, y: 11.625, category: candidate}
  - {id: 8, x: 6.875, y: 19.875, category: candidate}
  - {id: 9, x: 8.625, y: 16.125, category: candidate}
  - {id: 10, x: 8.625, y: 6.625, category: candidate}
