# WDT map file (docs/formats.md).
wdt_map: 1
name: U
split: test
topology: apartment
generator_seed: 206
mesh: U.obj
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
start: {x: 7.125, y: 7.125, heading_deg: 180.000}
targets:
  - {id: 1, x: 7.625, y: 13.125, category: los}
  - {id: 2, x: 5.375, y: 9.625, category: los}
  - {id: 3, x: 3.875, y: 13.375, category: los}
  - {id: 4, x: 0.625, y: 8.375, category: nlos1}
  - {id: 5, x: 15.875, y: 10.625, category: nlos1}
  - {id: 6, x: 10.875, y: 8.875, category: nlos1}
  - {id: 7, x: 16.625, y: 3.625, category: nlos2}
  - {id: 8, x: 6.125, y: 2.125, category: nlos2}
  - {id: 9, x: 11.875, y: 16.375, category: nlos2}
  - {id: 10, x: 1.625, y: 4.125, category: nlos2}
