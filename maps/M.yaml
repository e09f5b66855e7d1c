# WDT map file (docs/formats.md).
wdt_map: 1
name: M
split: train
topology: corridor
generator_seed: 113
mesh: M.obj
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
start: {x: 19.625, y: 16.125, heading_deg: -90.000}
targets:
  - {id: 1, x: 20.125, y: 1.625, category: los}
  - {id: 2, x: 15.375, y: 8.625, category: los}
  - {id: 3, x: 13.625, y: 15.375, category: los}
  - {id: 4, x: 7.625, y: 17.625, category: nlos1}
  - {id: 5, x: 12.375, y: 1.625, category: nlos1}
  - {id: 6, x: 6.625, y: 8.625, category: nlos1}
  - {id: 7, x: 1.875, y: 15.625, category: nlos2}
  - {id: 8, x: 0.875, y: 1.875, category: nlos2}
  - {id: 9, x: 6.625, y: 4.125, category: nlos2}
  - {id: 10, x: 9.875, y: 8.875, category: nlos2}
