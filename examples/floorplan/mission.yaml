# A floor plan as a GeoJSON partition: rooms are adjacent where their walls
# share more than 0.5 m; moves cost the distance between room centres.
environment:
  geojson: rooms.geojson
  tolerance: 0.5
  costs: distance
robots:
  - {name: R1, start: lab}
  - {name: R2, start: kitchen}
task: "G F (office & meeting) & G F lab"
