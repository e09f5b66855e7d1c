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
  - {id: 1, x: 14.625, y: 1.125, category: candidate}
  - {id: 2, x: 2.375, y: 9.625, category: candidate}
  - {id: 3, x: 6.125, y: 20.125, category: candidate}
  - {id: 4, x: 13.875, y: 8.375, category: candidate}
  - {id: 5, x: 16.875, y: 20.375, category: candidate}
  - {id: 6, x: 8.625, y: 3.875, category: candidate}
  - {id: 7, x: 18.875, y: 14.125, category: candidate}
  - {id: 8, x: 0.875, y: 3.875, category: candidate}
  - {id: 9, x: 1.625, y: 17.875, category: candidate}
  - {id: 10, x: 6.875, y: 13.625, category: candidate}
