# WDT map file (docs/formats.md).
wdt_map: 1
name: E
split: train
topology: corridor
generator_seed: 105
mesh: E.obj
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
start: {x: 6.125, y: 9.375, heading_deg: 0.000}
targets:
  - {id: 1, x: 18.125, y: 9.625, category: los}
  - {id: 2, x: 7.375, y: 4.875, category: los}
  - {id: 3, x: 10.375, y: 9.125, category: los}
  - {id: 4, x: 6.625, y: 16.375, category: nlos1}
  - {id: 5, x: 1.875, y: 4.875, category: nlos1}
  - {id: 6, x: 13.375, y: 11.125, category: nlos1}
  - {id: 7, x: 19.375, y: 18.875, category: nlos2}
  - {id: 8, x: 10.625, y: 0.625, category: nlos2}
  - {id: 9, x: 2.875, y: 16.875, category: nlos2}
  - {id: 10, x: 15.375, y: 16.125, category: nlos2}
