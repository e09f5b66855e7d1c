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
  - {id: 1, x: 7.875, y: 22.875, category: candidate}
  - {id: 2, x: 21.125, y: 22.875, category: candidate}
  - {id: 3, x: 2.625, y: 6.375, category: candidate}
  - {id: 4, x: 18.875, y: 3.875, category: candidate}
  - {id: 5, x: 11.125, y: 1.625, category: candidate}
  - {id: 6, x: 5.625, y: 13.625, category: candidate}
  - {id: 7, x: 20.375, y: 11.875, category: candidate}
  - {id: 8, x: 16.125, y: 17.375, category: candidate}
  - {id: 9, x: 13.875, y: 22.125, category: candidate}
  - {id: 10, x: 9.625, y: 17.625, category: candidate}
