# WDT map file (docs/formats.md).
wdt_map: 1
name: O
split: train
topology: open_plan
generator_seed: 115
mesh: O.obj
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
start: {x: 5.625, y: 11.375, heading_deg: -90.000}
targets:
  - {id: 1, x: 21.375, y: 18.125, category: los}
  - {id: 2, x: 7.125, y: 4.875, category: los}
  - {id: 3, x: 12.125, y: 18.625, category: los}
  - {id: 4, x: 21.625, y: 9.625, category: nlos1}
  - {id: 5, x: 1.875, y: 1.125, category: nlos1}
  - {id: 6, x: 12.625, y: 6.125, category: nlos1}
  - {id: 7, x: 1.625, y: 20.375, category: nlos2}
  - {id: 8, x: 20.625, y: 0.625, category: nlos2}
  - {id: 9, x: 17.875, y: 6.875, category: nlos2}
  - {id: 10, x: 16.375, y: 0.875, category: nlos2}
