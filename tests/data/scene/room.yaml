# A hand-made room for the scene tests (see make_fixtures.py).
wdt_map: 1
name: room
mesh: room.obj
units: m
up_axis: z
materials:
  floor_tile: concrete
  ceiling_tile: ceiling_board
  wall_paint: plasterboard
  pillar_wood: wood
start: {x: 0.6, y: 0.6, heading_deg: 90}
targets:
  - {id: 1, x: 3.4, y: 2.4, category: los}
  - {id: 2, x: 0.6, y: 2.4}
