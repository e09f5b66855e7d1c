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
  - {id: 1, x: 17.375, y: 1.875, category: candidate}
  - {id: 2, x: 15.625, y: 22.375, category: candidate}
  - {id: 3, x: 7.125, y: 1.125, category: candidate}
  - {id: 4, x: 14.875, y: 12.625, category: candidate}
  - {id: 5, x: 8.375, y: 20.125, category: candidate}
  - {id: 6, x: 2.875, y: 20.375, category: candidate}
  - {id: 7, x: 19.125, y: 8.625, category: candidate}
  - {id: 8, x: 1.125, y: 2.125, category: candidate}
  - {id: 9, x: 11.375, y: 6.375, category: candidate}
  - {id: 10, x: 4.875, y: 5.625, category: candidate}
