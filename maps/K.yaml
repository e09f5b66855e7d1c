# WDT map file (docs/formats.md).
wdt_map: 1
name: K
split: train
topology: open_plan
generator_seed: 111
mesh: K.obj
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
start: {x: 7.125, y: 18.375, heading_deg: 0.000}
targets:
  - {id: 1, x: 19.625, y: 7.125, category: candidate}
  - {id: 2, x: 3.375, y: 1.125, category: candidate}
  - {id: 3, x: 0.875, y: 11.875, category: candidate}
  - {id: 4, x: 14.125, y: 14.125, category: candidate}
  - {id: 5, x: 10.125, y: 2.375, category: candidate}
  - {id: 6, x: 21.875, y: 1.125, category: candidate}
  - {id: 7, x: 20.125, y: 12.625, category: candidate}
  - {id: 8, x: 7.625, y: 9.625, category: candidate}
  - {id: 9, x: 12.875, y: 18.625, category: candidate}
  - {id: 10, x: 15.625, y: 9.625, category: candidate}
