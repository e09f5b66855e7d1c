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
  - {id: 1, x: 18.875, y: 11.125, category: candidate}
  - {id: 2, x: 0.875, y: 6.125, category: candidate}
  - {id: 3, x: 14.375, y: 19.375, category: candidate}
  - {id: 4, x: 14.125, y: 2.125, category: candidate}
  - {id: 5, x: 7.375, y: 1.875, category: candidate}
  - {id: 6, x: 5.375, y: 11.875, category: candidate}
  - {id: 7, x: 8.875, y: 7.375, category: candidate}
  - {id: 8, x: 12.125, y: 14.375, category: candidate}
  - {id: 9, x: 19.875, y: 5.625, category: candidate}
  - {id: 10, x: 20.875, y: 18.875, category: candidate}
