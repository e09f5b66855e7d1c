# WDT map file (docs/formats.md).
wdt_map: 1
name: N
split: train
topology: offices
generator_seed: 114
mesh: N.obj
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
start: {x: 16.375, y: 19.625, heading_deg: -90.000}
targets:
  - {id: 1, x: 15.625, y: 7.875, category: los}
  - {id: 2, x: 13.125, y: 22.125, category: los}
  - {id: 3, x: 15.375, y: 12.625, category: los}
  - {id: 4, x: 20.125, y: 15.375, category: nlos1}
  - {id: 5, x: 19.125, y: 10.625, category: nlos1}
  - {id: 6, x: 18.375, y: 0.625, category: nlos1}
  - {id: 7, x: 1.875, y: 14.875, category: nlos2}
  - {id: 8, x: 8.625, y: 21.125, category: nlos2}
  - {id: 9, x: 8.625, y: 11.875, category: nlos2}
  - {id: 10, x: 4.375, y: 18.875, category: nlos2}
