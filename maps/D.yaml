# WDT map file (docs/formats.md).
wdt_map: 1
name: D
split: train
topology: hall
generator_seed: 104
mesh: D.obj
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
start: {x: 11.625, y: 8.125, heading_deg: 180.000}
targets:
  - {id: 1, x: 11.625, y: 18.625, category: los}
  - {id: 2, x: 3.875, y: 7.375, category: los}
  - {id: 3, x: 16.875, y: 10.625, category: los}
  - {id: 4, x: 4.875, y: 13.875, category: nlos1}
  - {id: 5, x: 6.375, y: 2.875, category: nlos1}
  - {id: 6, x: 17.875, y: 16.125, category: nlos1}
  - {id: 7, x: 14.375, y: 2.625, category: nlos2}
  - {id: 8, x: 1.375, y: 21.375, category: nlos2}
  - {id: 9, x: 4.875, y: 17.875, category: nlos2}
  - {id: 10, x: 4.125, y: 22.625, category: nlos2}
