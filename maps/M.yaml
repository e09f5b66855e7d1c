# WDT map file (docs/formats.md).
wdt_map: 1
name: M
split: train
topology: corridor
generator_seed: 113
mesh: M.obj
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
start: {x: 17.375, y: 2.625, heading_deg: 90.000}
targets:
  - {id: 1, x: 14.875, y: 11.125, category: los}
  - {id: 2, x: 19.125, y: 9.375, category: los}
  - {id: 3, x: 20.375, y: 17.625, category: los}
  - {id: 4, x: 13.625, y: 17.375, category: nlos1}
  - {id: 5, x: 10.625, y: 1.625, category: nlos1}
  - {id: 6, x: 10.625, y: 6.625, category: nlos1}
  - {id: 7, x: 7.375, y: 12.125, category: nlos2}
  - {id: 8, x: 5.375, y: 0.625, category: nlos2}
  - {id: 9, x: 6.625, y: 7.125, category: nlos2}
  - {id: 10, x: 1.125, y: 1.875, category: nlos2}
