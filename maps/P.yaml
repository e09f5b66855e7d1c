# WDT map file (docs/formats.md).
wdt_map: 1
name: P
split: test
topology: l_shape
generator_seed: 201
mesh: P.obj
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
start: {x: 11.625, y: 9.875, heading_deg: 0.000}
targets:
  - {id: 1, x: 16.375, y: 20.125, category: candidate}
  - {id: 2, x: 21.375, y: 2.875, category: candidate}
  - {id: 3, x: 1.625, y: 2.875, category: candidate}
  - {id: 4, x: 1.875, y: 9.625, category: candidate}
  - {id: 5, x: 19.125, y: 11.375, category: candidate}
  - {id: 6, x: 11.125, y: 1.875, category: candidate}
  - {id: 7, x: 20.375, y: 21.625, category: candidate}
  - {id: 8, x: 15.375, y: 6.875, category: candidate}
  - {id: 9, x: 20.125, y: 15.875, category: candidate}
  - {id: 10, x: 13.375, y: 16.875, category: candidate}
