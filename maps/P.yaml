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
  - {id: 1, x: 11.375, y: 0.875, category: los}
  - {id: 2, x: 6.125, y: 7.375, category: los}
  - {id: 3, x: 15.875, y: 5.625, category: los}
  - {id: 4, x: 16.625, y: 17.375, category: nlos1}
  - {id: 5, x: 2.625, y: 2.375, category: nlos1}
  - {id: 6, x: 18.625, y: 2.125, category: nlos1}
  - {id: 7, x: 2.125, y: 10.125, category: nlos2}
  - {id: 8, x: 13.375, y: 14.875, category: nlos2}
  - {id: 9, x: 19.875, y: 15.875, category: nlos2}
  - {id: 10, x: 4.875, y: 4.375, category: nlos2}
