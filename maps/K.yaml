# WDT map file (docs/formats.md).
wdt_map: 1
name: K
split: train
topology: open_plan
generator_seed: 111
mesh: K.obj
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
start: {x: 7.125, y: 18.375, heading_deg: 0.000}
targets:
  - {id: 1, x: 17.125, y: 15.625, category: los}
  - {id: 2, x: 21.375, y: 12.125, category: los}
  - {id: 3, x: 12.625, y: 14.875, category: los}
  - {id: 4, x: 9.625, y: 6.375, category: nlos1}
  - {id: 5, x: 14.125, y: 8.375, category: nlos1}
  - {id: 6, x: 5.125, y: 13.375, category: nlos1}
  - {id: 7, x: 2.125, y: 7.625, category: nlos2}
  - {id: 8, x: 3.125, y: 1.375, category: nlos2}
  - {id: 9, x: 21.375, y: 1.625, category: nlos2}
  - {id: 10, x: 12.875, y: 11.875, category: nlos2}
