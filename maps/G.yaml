# WDT map file (docs/formats.md).
wdt_map: 1
name: G
split: train
topology: open_plan
generator_seed: 107
mesh: G.obj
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
start: {x: 11.125, y: 4.625, heading_deg: 90.000}
targets:
  - {id: 1, x: 16.875, y: 11.125, category: los}
  - {id: 2, x: 12.625, y: 17.625, category: los}
  - {id: 3, x: 18.625, y: 5.875, category: los}
  - {id: 4, x: 5.375, y: 10.875, category: nlos1}
  - {id: 5, x: 19.375, y: 17.875, category: nlos1}
  - {id: 6, x: 0.875, y: 19.375, category: nlos1}
  - {id: 7, x: 0.625, y: 4.375, category: nlos2}
  - {id: 8, x: 7.375, y: 19.625, category: nlos2}
  - {id: 9, x: 2.875, y: 12.625, category: nlos2}
  - {id: 10, x: 3.125, y: 1.625, category: nlos2}
