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
  - {id: 1, x: 11.875, y: 16.875, category: los}
  - {id: 2, x: 23.375, y: 17.625, category: los}
  - {id: 3, x: 5.625, y: 10.625, category: los}
  - {id: 4, x: 3.125, y: 20.625, category: nlos1}
  - {id: 5, x: 18.125, y: 14.125, category: nlos1}
  - {id: 6, x: 13.875, y: 1.625, category: nlos1}
  - {id: 7, x: 3.375, y: 3.375, category: nlos2}
  - {id: 8, x: 21.125, y: 4.875, category: nlos2}
  - {id: 9, x: 18.625, y: 0.625, category: nlos2}
  - {id: 10, x: 0.875, y: 0.625, category: nlos2}
