# WDT map file (docs/formats.md).
wdt_map: 1
name: L
split: train
topology: hall
generator_seed: 112
mesh: L.obj
units: m
up_axis: z
materials:
  ceiling_board: ceiling_board
  concrete: concrete
  double_glazing: double_glazing
  drywall_partition: drywall_partition
  metal: metal
  single_glazing: single_glazing
  wood_door: wood_door
  wood_shell: wood_shell
material_rules: {floor: concrete, ceiling: ceiling_board, wall: plasterboard}
floor_z: 0.000
grid: {cell: 0.250, robot_radius: 0.150, robot_height: 1.200, floor_clearance: 0.050}
radio: {tx_height: 1.500, rx_height: 1.000}
start: {x: 14.875, y: 2.125, heading_deg: 90.000}
targets:
  - {id: 1, x: 17.125, y: 18.375, category: los}
  - {id: 2, x: 11.875, y: 8.625, category: los}
  - {id: 3, x: 21.625, y: 4.125, category: los}
  - {id: 4, x: 0.875, y: 19.375, category: nlos1}
  - {id: 5, x: 7.375, y: 15.625, category: nlos1}
  - {id: 6, x: 1.375, y: 8.875, category: nlos1}
  - {id: 7, x: 7.625, y: 1.875, category: nlos2}
  - {id: 8, x: 3.125, y: 13.625, category: nlos2}
  - {id: 9, x: 12.625, y: 17.375, category: nlos2}
  - {id: 10, x: 3.375, y: 1.625, category: nlos2}
