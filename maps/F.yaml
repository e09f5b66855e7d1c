# WDT map file (docs/formats.md).
wdt_map: 1
name: F
split: train
topology: offices
generator_seed: 106
mesh: F.obj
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
start: {x: 15.375, y: 6.125, heading_deg: 180.000}
targets:
  - {id: 1, x: 15.875, y: 20.375, category: los}
  - {id: 2, x: 1.125, y: 5.625, category: los}
  - {id: 3, x: 6.625, y: 6.375, category: los}
  - {id: 4, x: 19.875, y: 0.625, category: nlos1}
  - {id: 5, x: 5.375, y: 1.875, category: nlos1}
  - {id: 6, x: 18.625, y: 13.375, category: nlos1}
  - {id: 7, x: 21.125, y: 9.375, category: nlos2}
  - {id: 8, x: 11.375, y: 11.875, category: nlos2}
  - {id: 9, x: 22.625, y: 16.625, category: nlos2}
  - {id: 10, x: 1.875, y: 10.625, category: nlos2}
