# WDT map file (docs/formats.md).
wdt_map: 1
name: S
split: test
topology: l_shape
generator_seed: 204
mesh: S.obj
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
start: {x: 7.125, y: 17.625, heading_deg: 180.000}
targets:
  - {id: 1, x: 18.125, y: 19.125, category: los}
  - {id: 2, x: 11.875, y: 18.625, category: los}
  - {id: 3, x: 11.875, y: 14.125, category: los}
  - {id: 4, x: 4.875, y: 1.125, category: nlos1}
  - {id: 5, x: 7.375, y: 7.125, category: nlos1}
  - {id: 6, x: 9.625, y: 22.625, category: nlos1}
  - {id: 7, x: 19.125, y: 13.125, category: nlos2}
  - {id: 8, x: 1.375, y: 6.875, category: nlos2}
  - {id: 9, x: 15.125, y: 15.875, category: nlos2}
  - {id: 10, x: 2.125, y: 13.625, category: nlos2}
