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
  - {id: 1, x: 21.625, y: 15.375, category: candidate}
  - {id: 2, x: 17.375, y: 0.875, category: candidate}
  - {id: 3, x: 2.375, y: 16.875, category: candidate}
  - {id: 4, x: 4.375, y: 1.375, category: candidate}
  - {id: 5, x: 4.625, y: 10.625, category: candidate}
  - {id: 6, x: 11.875, y: 18.875, category: candidate}
  - {id: 7, x: 8.875, y: 6.625, category: candidate}
  - {id: 8, x: 1.125, y: 6.625, category: candidate}
  - {id: 9, x: 20.875, y: 8.375, category: candidate}
  - {id: 10, x: 11.625, y: 1.875, category: candidate}
