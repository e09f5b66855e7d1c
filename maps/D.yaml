# WDT map file (docs/formats.md).
wdt_map: 1
name: D
split: train
topology: hall
generator_seed: 104
mesh: D.obj
units: m
up_axis: z
materials:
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
start: {x: 11.625, y: 21.375, heading_deg: -90.000}
targets:
  - {id: 1, x: 10.125, y: 9.625, category: los}
  - {id: 2, x: 12.125, y: 3.375, category: los}
  - {id: 3, x: 11.875, y: 14.625, category: los}
  - {id: 4, x: 16.125, y: 18.625, category: nlos1}
  - {id: 5, x: 13.125, y: 9.375, category: nlos1}
  - {id: 6, x: 8.125, y: 17.875, category: nlos1}
  - {id: 7, x: 3.625, y: 1.375, category: nlos2}
  - {id: 8, x: 1.375, y: 18.375, category: nlos2}
  - {id: 9, x: 2.625, y: 9.875, category: nlos2}
  - {id: 10, x: 7.125, y: 22.625, category: nlos2}
