# WDT map file (docs/formats.md).
wdt_map: 1
name: K
split: train
topology: open_plan
generator_seed: 111
mesh: K.obj
units: m
up_axis: z
materials:
  brick: brick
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
start: {x: 2.125, y: 8.625, heading_deg: 0.000}
targets:
  - {id: 1, x: 15.375, y: 10.125, category: los}
  - {id: 2, x: 8.875, y: 5.875, category: los}
  - {id: 3, x: 16.125, y: 6.125, category: los}
  - {id: 4, x: 6.375, y: 16.125, category: nlos1}
  - {id: 5, x: 7.875, y: 1.625, category: nlos1}
  - {id: 6, x: 21.875, y: 8.125, category: nlos1}
  - {id: 7, x: 17.125, y: 18.375, category: nlos2}
  - {id: 8, x: 20.375, y: 3.875, category: nlos2}
  - {id: 9, x: 2.375, y: 1.875, category: nlos2}
  - {id: 10, x: 11.125, y: 18.625, category: nlos2}
