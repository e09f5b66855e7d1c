# WDT map file (docs/formats.md).
wdt_map: 1
name: U
split: test
topology: apartment
generator_seed: 206
mesh: U.obj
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
start: {x: 11.625, y: 15.875, heading_deg: 90.000}
targets:
  - {id: 1, x: 8.875, y: 0.875, category: candidate}
  - {id: 2, x: 17.875, y: 9.125, category: candidate}
  - {id: 3, x: 1.125, y: 15.875, category: candidate}
  - {id: 4, x: 9.625, y: 7.625, category: candidate}
  - {id: 5, x: 1.625, y: 3.125, category: candidate}
  - {id: 6, x: 15.375, y: 3.875, category: candidate}
  - {id: 7, x: 17.125, y: 15.375, category: candidate}
  - {id: 8, x: 1.375, y: 10.125, category: candidate}
  - {id: 9, x: 4.625, y: 12.375, category: candidate}
  - {id: 10, x: 9.625, y: 12.875, category: candidate}
