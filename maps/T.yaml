# WDT map file (docs/formats.md).
wdt_map: 1
name: T
split: test
topology: u_shape
generator_seed: 205
mesh: T.obj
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
start: {x: 6.875, y: 11.375, heading_deg: 90.000}
targets:
  - {id: 1, x: 1.875, y: 13.625, category: los}
  - {id: 2, x: 6.875, y: 18.625, category: los}
  - {id: 3, x: 7.625, y: 0.875, category: los}
  - {id: 4, x: 7.875, y: 5.625, category: nlos1}
  - {id: 5, x: 2.125, y: 6.625, category: nlos1}
  - {id: 6, x: 11.125, y: 7.375, category: nlos1}
  - {id: 7, x: 3.875, y: 3.125, category: nlos2}
  - {id: 8, x: 11.875, y: 3.375, category: nlos2}
  - {id: 9, x: 2.125, y: 0.625, category: nlos2}
  - {id: 10, x: 15.125, y: 3.875, category: nlos2}
