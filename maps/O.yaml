# WDT map file (docs/formats.md).
wdt_map: 1
name: O
split: train
topology: open_plan
generator_seed: 115
mesh: O.obj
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
start: {x: 15.875, y: 13.875, heading_deg: 0.000}
targets:
  - {id: 1, x: 5.375, y: 12.375, category: los}
  - {id: 2, x: 3.875, y: 4.875, category: los}
  - {id: 3, x: 22.375, y: 10.625, category: los}
  - {id: 4, x: 15.375, y: 20.125, category: nlos1}
  - {id: 5, x: 9.875, y: 1.125, category: nlos1}
  - {id: 6, x: 12.375, y: 7.625, category: nlos1}
  - {id: 7, x: 2.625, y: 19.625, category: nlos2}
  - {id: 8, x: 17.625, y: 0.875, category: nlos2}
  - {id: 9, x: 20.625, y: 20.125, category: nlos2}
  - {id: 10, x: 13.875, y: 0.625, category: nlos2}
