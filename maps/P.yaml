# WDT map file (docs/formats.md).
wdt_map: 1
name: P
split: test
topology: l_shape
generator_seed: 201
mesh: P.obj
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
start: {x: 14.375, y: 9.125, heading_deg: -90.000}
targets:
  - {id: 1, x: 14.625, y: 1.625, category: los}
  - {id: 2, x: 5.625, y: 8.125, category: los}
  - {id: 3, x: 8.875, y: 5.375, category: los}
  - {id: 4, x: 16.375, y: 21.625, category: nlos1}
  - {id: 5, x: 20.125, y: 3.375, category: nlos1}
  - {id: 6, x: 4.375, y: 3.625, category: nlos1}
  - {id: 7, x: 19.875, y: 16.125, category: nlos2}
  - {id: 8, x: 2.875, y: 9.875, category: nlos2}
  - {id: 9, x: 17.375, y: 18.125, category: nlos2}
  - {id: 10, x: 0.875, y: 1.625, category: nlos2}
