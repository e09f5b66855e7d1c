# WDT map file (docs/formats.md).
wdt_map: 1
name: Q
split: test
topology: u_shape
generator_seed: 202
mesh: Q.obj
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
start: {x: 7.875, y: 18.875, heading_deg: 180.000}
targets:
  - {id: 1, x: 16.125, y: 18.625, category: los}
  - {id: 2, x: 6.375, y: 25.125, category: los}
  - {id: 3, x: 1.125, y: 19.125, category: los}
  - {id: 4, x: 13.375, y: 22.125, category: nlos1}
  - {id: 5, x: 1.875, y: 24.125, category: nlos1}
  - {id: 6, x: 12.875, y: 14.125, category: nlos1}
  - {id: 7, x: 19.375, y: 14.625, category: nlos2}
  - {id: 8, x: 17.125, y: 24.375, category: nlos2}
  - {id: 9, x: 13.375, y: 9.125, category: nlos2}
  - {id: 10, x: 20.375, y: 19.375, category: nlos2}
