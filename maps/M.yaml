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
  - {id: 1, x: 4.625, y: 15.125, category: candidate}
  - {id: 2, x: 18.375, y: 13.125, category: candidate}
  - {id: 3, x: 2.125, y: 4.875, category: candidate}
  - {id: 4, x: 9.375, y: 5.375, category: candidate}
  - {id: 5, x: 12.125, y: 11.625, category: candidate}
  - {id: 6, x: 7.875, y: 11.875, category: candidate}
  - {id: 7, x: 19.625, y: 8.875, category: candidate}
  - {id: 8, x: 9.625, y: 17.375, category: candidate}
  - {id: 9, x: 17.375, y: 17.375, category: candidate}
  - {id: 10, x: 6.375, y: 1.875, category: candidate}
