# WDT map file (docs/formats.md).
wdt_map: 1
name: Q
split: test
topology: u_shape
generator_seed: 202
mesh: Q.obj
units: m
up_axis: z
materials:
  ceiling_board: ceiling_board
  concrete: concrete
  double_glazing: double_glazing
  drywall_partition: drywall_partition
  metal: metal
  wood_door: wood_door
  wood_shell: wood_shell
material_rules: {floor: concrete, ceiling: ceiling_board, wall: plasterboard}
floor_z: 0.000
grid: {cell: 0.250, robot_radius: 0.150, robot_height: 1.200, floor_clearance: 0.050}
radio: {tx_height: 1.500, rx_height: 1.000}
start: {x: 13.125, y: 15.375, heading_deg: 90.000}
targets:
  - {id: 1, x: 13.375, y: 21.625, category: los}
  - {id: 2, x: 20.375, y: 19.125, category: los}
  - {id: 3, x: 18.625, y: 14.875, category: los}
  - {id: 4, x: 14.875, y: 7.375, category: nlos1}
  - {id: 5, x: 7.875, y: 19.125, category: nlos1}
  - {id: 6, x: 11.375, y: 8.375, category: nlos1}
  - {id: 7, x: 5.625, y: 2.375, category: nlos2}
  - {id: 8, x: 2.375, y: 21.375, category: nlos2}
  - {id: 9, x: 11.375, y: 2.375, category: nlos2}
  - {id: 10, x: 16.625, y: 2.625, category: nlos2}
