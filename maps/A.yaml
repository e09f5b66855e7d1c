# WDT map file (docs/formats.md).
wdt_map: 1
name: A
split: train
topology: corridor
generator_seed: 101
mesh: A.obj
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
start: {x: 11.375, y: 14.625, heading_deg: -90.000}
targets:
  - {id: 1, x: 11.625, y: 5.125, category: los}
  - {id: 2, x: 18.625, y: 14.375, category: los}
  - {id: 3, x: 12.625, y: 10.625, category: los}
  - {id: 4, x: 6.125, y: 14.875, category: nlos1}
  - {id: 5, x: 6.375, y: 6.125, category: nlos1}
  - {id: 6, x: 18.625, y: 20.875, category: nlos1}
  - {id: 7, x: 6.125, y: 10.125, category: nlos2}
  - {id: 8, x: 1.625, y: 19.625, category: nlos2}
  - {id: 9, x: 8.625, y: 17.125, category: nlos2}
  - {id: 10, x: 17.625, y: 8.625, category: nlos2}
