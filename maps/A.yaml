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
  ceiling_board: ceiling_board
  concrete: concrete
  double_glazing: double_glazing
  drywall_partition: drywall_partition
  single_glazing: single_glazing
  wood_door: wood_door
  wood_shell: wood_shell
material_rules: {floor: concrete, ceiling: ceiling_board, wall: plasterboard}
floor_z: 0.000
grid: {cell: 0.250, robot_radius: 0.150, robot_height: 1.200, floor_clearance: 0.050}
radio: {tx_height: 1.500, rx_height: 1.000}
start: {x: 11.625, y: 14.625, heading_deg: -90.000}
targets:
  - {id: 1, x: 11.875, y: 4.875, category: los}
  - {id: 2, x: 10.625, y: 18.375, category: los}
  - {id: 3, x: 18.375, y: 12.875, category: los}
  - {id: 4, x: 15.375, y: 7.375, category: nlos1}
  - {id: 5, x: 7.375, y: 6.375, category: nlos1}
  - {id: 6, x: 18.125, y: 20.875, category: nlos1}
  - {id: 7, x: 0.875, y: 12.375, category: nlos2}
  - {id: 8, x: 2.125, y: 18.875, category: nlos2}
  - {id: 9, x: 2.875, y: 7.125, category: nlos2}
  - {id: 10, x: 0.875, y: 2.625, category: nlos2}
