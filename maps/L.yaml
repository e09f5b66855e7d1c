# WDT map file (docs/formats.md).
wdt_map: 1
name: L
split: train
topology: hall
generator_seed: 112
mesh: L.obj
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
start: {x: 12.125, y: 10.875, heading_deg: 180.000}
targets:
  - {id: 1, x: 6.625, y: 15.375, category: los}
  - {id: 2, x: 6.625, y: 6.125, category: los}
  - {id: 3, x: 1.375, y: 8.375, category: los}
  - {id: 4, x: 17.375, y: 19.375, category: nlos1}
  - {id: 5, x: 20.125, y: 6.625, category: nlos1}
  - {id: 6, x: 18.875, y: 14.625, category: nlos1}
  - {id: 7, x: 2.625, y: 13.375, category: nlos2}
  - {id: 8, x: 5.125, y: 3.125, category: nlos2}
  - {id: 9, x: 5.625, y: 18.625, category: nlos2}
  - {id: 10, x: 21.625, y: 2.875, category: nlos2}
