# WDT map file (docs/formats.md).
wdt_map: 1
name: J
split: train
topology: offices
generator_seed: 110
mesh: J.obj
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
start: {x: 19.625, y: 6.375, heading_deg: 180.000}
targets:
  - {id: 1, x: 5.875, y: 6.375, category: los}
  - {id: 2, x: 21.375, y: 10.125, category: los}
  - {id: 3, x: 15.875, y: 6.875, category: los}
  - {id: 4, x: 17.375, y: 17.125, category: nlos1}
  - {id: 5, x: 12.125, y: 1.625, category: nlos1}
  - {id: 6, x: 14.125, y: 11.625, category: nlos1}
  - {id: 7, x: 21.625, y: 22.625, category: nlos2}
  - {id: 8, x: 11.125, y: 17.625, category: nlos2}
  - {id: 9, x: 9.375, y: 12.125, category: nlos2}
  - {id: 10, x: 16.625, y: 21.625, category: nlos2}
