# scenarios/head_hs6.5.yaml with the hull read from a mesh file (ships/ropax_mesh.yaml): the
# path from a hull of one's own to the coupled plant and the environments (docs/own_ship.md).
name: head_hs6.5_mesh_hull
ship: ships/ropax_mesh.yaml
seakeeping: seakeeping/ropax.yaml
propulsion: propulsion/ropax_twin_screw.yaml
engine: engines/medium_speed_12v51.yaml
sea_state: seastates/head_hs6.5_tz12.5.yaml
speed_kn: 24.0
duration: 3600.0
seed: 1
