# WDT map file (docs/formats.md).
wdt_map: 1
name: I
split: train
topology: corridor
generator_seed: 109
mesh: I.obj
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
start: {x: 22.125, y: 10.125, heading_deg: 180.000}
targets:
  - {id: 1, x: 7.125, y: 10.625, category: los}
  - {id: 2, x: 19.375, y: 13.625, category: los}
  - {id: 3, x: 11.375, y: 10.375, category: los}
  - {id: 4, x: 17.125, y: 8.125, category: nlos1}
  - {id: 5, x: 21.875, y: 19.125, category: nlos1}
  - {id: 6, x: 20.125, y: 6.375, category: nlos1}
  - {id: 7, x: 2.125, y: 11.875, category: nlos2}
  - {id: 8, x: 23.625, y: 2.625, category: nlos2}
  - {id: 9, x: 10.375, y: 0.625, category: nlos2}
  - {id: 10, x: 18.375, y: 19.375, category: nlos2}
