# WDT map file (docs/formats.md).
wdt_map: 1
name: G
split: train
topology: open_plan
generator_seed: 107
mesh: G.obj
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
start: {x: 2.625, y: 18.875, heading_deg: -90.000}
targets:
  - {id: 1, x: 2.125, y: 1.375, category: los}
  - {id: 2, x: 1.875, y: 10.625, category: los}
  - {id: 3, x: 0.625, y: 6.375, category: los}
  - {id: 4, x: 8.125, y: 5.875, category: nlos1}
  - {id: 5, x: 7.625, y: 15.125, category: nlos1}
  - {id: 6, x: 6.375, y: 19.125, category: nlos1}
  - {id: 7, x: 16.625, y: 17.375, category: nlos2}
  - {id: 8, x: 15.625, y: 9.875, category: nlos2}
  - {id: 9, x: 11.375, y: 19.375, category: nlos2}
  - {id: 10, x: 15.375, y: 2.625, category: nlos2}
