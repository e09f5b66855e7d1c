# WDT map file (docs/formats.md).
wdt_map: 1
name: E
split: train
topology: corridor
generator_seed: 105
mesh: E.obj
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
start: {x: 17.875, y: 9.375, heading_deg: 180.000}
targets:
  - {id: 1, x: 8.875, y: 9.625, category: los}
  - {id: 2, x: 17.875, y: 4.625, category: los}
  - {id: 3, x: 13.375, y: 9.125, category: los}
  - {id: 4, x: 3.625, y: 6.625, category: nlos1}
  - {id: 5, x: 17.625, y: 15.875, category: nlos1}
  - {id: 6, x: 13.375, y: 2.625, category: nlos1}
  - {id: 7, x: 3.875, y: 12.625, category: nlos2}
  - {id: 8, x: 8.875, y: 0.625, category: nlos2}
  - {id: 9, x: 8.125, y: 19.625, category: nlos2}
  - {id: 10, x: 18.875, y: 19.375, category: nlos2}
