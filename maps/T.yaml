# WDT map file (docs/formats.md).
wdt_map: 1
name: T
split: test
topology: u_shape
generator_seed: 205
mesh: T.obj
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
start: {x: 17.125, y: 14.625, heading_deg: -90.000}
targets:
  - {id: 1, x: 15.875, y: 7.125, category: los}
  - {id: 2, x: 23.875, y: 13.625, category: los}
  - {id: 3, x: 20.375, y: 12.875, category: los}
  - {id: 4, x: 13.375, y: 2.875, category: nlos1}
  - {id: 5, x: 22.125, y: 6.375, category: nlos1}
  - {id: 6, x: 21.125, y: 16.875, category: nlos1}
  - {id: 7, x: 4.125, y: 18.125, category: nlos2}
  - {id: 8, x: 6.625, y: 9.625, category: nlos2}
  - {id: 9, x: 21.625, y: 0.625, category: nlos2}
  - {id: 10, x: 3.625, y: 3.125, category: nlos2}
