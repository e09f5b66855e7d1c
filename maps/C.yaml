# WDT map file (docs/formats.md).
wdt_map: 1
name: C
split: train
topology: open_plan
generator_seed: 103
mesh: C.obj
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
start: {x: 4.125, y: 12.875, heading_deg: -90.000}
targets:
  - {id: 1, x: 17.125, y: 1.125, category: los}
  - {id: 2, x: 9.125, y: 4.625, category: los}
  - {id: 3, x: 4.875, y: 21.875, category: los}
  - {id: 4, x: 17.625, y: 16.125, category: nlos1}
  - {id: 5, x: 10.625, y: 16.125, category: nlos1}
  - {id: 6, x: 1.625, y: 3.375, category: nlos1}
  - {id: 7, x: 17.875, y: 21.875, category: nlos2}
  - {id: 8, x: 19.375, y: 8.125, category: nlos2}
  - {id: 9, x: 13.875, y: 21.875, category: nlos2}
  - {id: 10, x: 20.375, y: 18.875, category: nlos2}
