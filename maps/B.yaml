# WDT map file (docs/formats.md).
wdt_map: 1
name: B
split: train
topology: offices
generator_seed: 102
mesh: B.obj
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
start: {x: 14.125, y: 11.625, heading_deg: 180.000}
targets:
  - {id: 1, x: 7.375, y: 11.375, category: los}
  - {id: 2, x: 17.875, y: 12.875, category: los}
  - {id: 3, x: 1.625, y: 9.875, category: los}
  - {id: 4, x: 16.125, y: 4.625, category: nlos1}
  - {id: 5, x: 10.875, y: 7.125, category: nlos1}
  - {id: 6, x: 15.875, y: 20.625, category: nlos1}
  - {id: 7, x: 1.875, y: 13.125, category: nlos2}
  - {id: 8, x: 19.125, y: 7.875, category: nlos2}
  - {id: 9, x: 11.875, y: 17.875, category: nlos2}
  - {id: 10, x: 17.625, y: 1.125, category: nlos2}
