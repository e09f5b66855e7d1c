# WDT map file (docs/formats.md).
wdt_map: 1
name: J
split: train
topology: offices
generator_seed: 110
mesh: J.obj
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
start: {x: 9.375, y: 6.625, heading_deg: 0.000}
targets:
  - {id: 1, x: 17.375, y: 6.375, category: los}
  - {id: 2, x: 4.375, y: 6.625, category: los}
  - {id: 3, x: 12.875, y: 6.875, category: los}
  - {id: 4, x: 11.125, y: 20.375, category: nlos1}
  - {id: 5, x: 17.375, y: 10.125, category: nlos1}
  - {id: 6, x: 14.375, y: 2.125, category: nlos1}
  - {id: 7, x: 8.375, y: 14.875, category: nlos2}
  - {id: 8, x: 21.125, y: 12.125, category: nlos2}
  - {id: 9, x: 2.875, y: 9.875, category: nlos2}
  - {id: 10, x: 3.375, y: 2.625, category: nlos2}
