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
  ceiling_board: ceiling_board
  concrete: concrete
  double_glazing: double_glazing
  drywall_partition: drywall_partition
  metal: metal
  single_glazing: single_glazing
  wood_door: wood_door
  wood_shell: wood_shell
material_rules: {floor: concrete, ceiling: ceiling_board, wall: plasterboard}
floor_z: 0.000
grid: {cell: 0.250, robot_radius: 0.150, robot_height: 1.200, floor_clearance: 0.050}
radio: {tx_height: 1.500, rx_height: 1.000}
start: {x: 5.875, y: 10.625, heading_deg: 90.000}
targets:
  - {id: 1, x: 14.375, y: 11.625, category: los}
  - {id: 2, x: 5.625, y: 18.375, category: los}
  - {id: 3, x: 5.625, y: 2.375, category: los}
  - {id: 4, x: 1.625, y: 1.875, category: nlos1}
  - {id: 5, x: 18.375, y: 11.625, category: nlos1}
  - {id: 6, x: 1.125, y: 7.125, category: nlos1}
  - {id: 7, x: 11.125, y: 4.375, category: nlos2}
  - {id: 8, x: 13.625, y: 18.875, category: nlos2}
  - {id: 9, x: 18.125, y: 0.875, category: nlos2}
  - {id: 10, x: 21.125, y: 18.125, category: nlos2}
