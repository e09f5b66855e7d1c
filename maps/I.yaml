# WDT map file (docs/formats.md).
wdt_map: 1
name: I
split: train
topology: corridor
generator_seed: 109
mesh: I.obj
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
start: {x: 15.375, y: 10.375, heading_deg: 180.000}
targets:
  - {id: 1, x: 5.625, y: 10.625, category: los}
  - {id: 2, x: 24.125, y: 10.625, category: los}
  - {id: 3, x: 2.125, y: 10.375, category: los}
  - {id: 4, x: 10.875, y: 14.125, category: nlos1}
  - {id: 5, x: 18.125, y: 16.625, category: nlos1}
  - {id: 6, x: 19.625, y: 5.125, category: nlos1}
  - {id: 7, x: 5.625, y: 0.625, category: nlos2}
  - {id: 8, x: 23.625, y: 19.625, category: nlos2}
  - {id: 9, x: 11.625, y: 19.875, category: nlos2}
  - {id: 10, x: 14.625, y: 1.125, category: nlos2}
