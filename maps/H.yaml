# WDT map file (docs/formats.md).
wdt_map: 1
name: H
split: train
topology: hall
generator_seed: 108
mesh: H.obj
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
start: {x: 9.125, y: 11.125, heading_deg: 0.000}
targets:
  - {id: 1, x: 22.875, y: 10.625, category: los}
  - {id: 2, x: 17.625, y: 13.625, category: los}
  - {id: 3, x: 12.875, y: 6.875, category: los}
  - {id: 4, x: 12.125, y: 20.125, category: nlos1}
  - {id: 5, x: 0.625, y: 1.375, category: nlos1}
  - {id: 6, x: 5.375, y: 7.625, category: nlos1}
  - {id: 7, x: 1.125, y: 19.375, category: nlos2}
  - {id: 8, x: 21.875, y: 0.625, category: nlos2}
  - {id: 9, x: 5.875, y: 0.625, category: nlos2}
  - {id: 10, x: 20.625, y: 21.375, category: nlos2}
