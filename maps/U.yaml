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
  - {id: 1, x: 10.375, y: 13.125, category: los}
  - {id: 2, x: 8.875, y: 17.125, category: los}
  - {id: 3, x: 12.875, y: 18.625, category: los}
  - {id: 4, x: 8.625, y: 6.625, category: nlos1}
  - {id: 5, x: 16.375, y: 17.875, category: nlos1}
  - {id: 6, x: 14.875, y: 14.125, category: nlos1}
  - {id: 7, x: 1.375, y: 12.875, category: nlos2}
  - {id: 8, x: 9.375, y: 1.625, category: nlos2}
  - {id: 9, x: 17.125, y: 10.875, category: nlos2}
  - {id: 10, x: 12.875, y: 8.125, category: nlos2}
