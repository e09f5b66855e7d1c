# WDT map file (docs/formats.md).
wdt_map: 1
name: R
split: test
topology: apartment
generator_seed: 203
mesh: R.obj
units: m
up_axis: z
materials:
  brick: brick
  ceiling_board: ceiling_board
  concrete: concrete
  double_glazing: double_glazing
  drywall_partition: drywall_partition
  wood_door: wood_door
  wood_shell: wood_shell
material_rules: {floor: concrete, ceiling: ceiling_board, wall: plasterboard}
floor_z: 0.000
grid: {cell: 0.250, robot_radius: 0.150, robot_height: 1.200, floor_clearance: 0.050}
radio: {tx_height: 1.500, rx_height: 1.000}
start: {x: 3.875, y: 13.625, heading_deg: 90.000}
targets:
  - {id: 1, x: 5.375, y: 8.375, category: los}
  - {id: 2, x: 1.875, y: 20.875, category: los}
  - {id: 3, x: 0.875, y: 14.875, category: los}
  - {id: 4, x: 7.125, y: 19.625, category: nlos1}
  - {id: 5, x: 9.125, y: 4.125, category: nlos1}
  - {id: 6, x: 1.125, y: 8.875, category: nlos1}
  - {id: 7, x: 16.625, y: 15.375, category: nlos2}
  - {id: 8, x: 1.375, y: 2.375, category: nlos2}
  - {id: 9, x: 18.875, y: 6.375, category: nlos2}
  - {id: 10, x: 5.875, y: 2.875, category: nlos2}
