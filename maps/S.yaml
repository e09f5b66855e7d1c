# WDT map file (docs/formats.md).
wdt_map: 1
name: S
split: test
topology: l_shape
generator_seed: 204
mesh: S.obj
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
start: {x: 5.375, y: 18.875, heading_deg: -90.000}
targets:
  - {id: 1, x: 19.625, y: 18.875, category: los}
  - {id: 2, x: 4.875, y: 8.375, category: los}
  - {id: 3, x: 10.125, y: 18.375, category: los}
  - {id: 4, x: 7.875, y: 0.625, category: nlos1}
  - {id: 5, x: 1.875, y: 6.375, category: nlos1}
  - {id: 6, x: 2.125, y: 21.625, category: nlos1}
  - {id: 7, x: 15.625, y: 14.875, category: nlos2}
  - {id: 8, x: 2.625, y: 13.375, category: nlos2}
  - {id: 9, x: 10.125, y: 22.625, category: nlos2}
  - {id: 10, x: 17.875, y: 22.625, category: nlos2}
