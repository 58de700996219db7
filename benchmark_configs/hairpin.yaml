# Where real impacts pay (scripts/contact_value_study.py): a long planar hairpin. A divider splits a
# 10 m x 4 m workspace into a lower and an upper lane, joined by a 1 m gap at x in [8.5, 9.5] in front of an
# end wall. The lanes are long enough to reach velocity.max = 6 m/s at acceleration.max = 5 m/s^2, so a
# collision-free U-turn must brake from full speed, while a bounce off the end wall turns at once (impact at
# normal speed up to 6 m/s, below the 6.5 m/s the vehicle survives). Walls 2 m tall (z in [-1, 1]), planar
# flight at z = 0.
bounds: {min: [0, 0, -1], max: [10, 4, 1]}
obstacles:
  - name: divider        # x in [0, 8.5], y in [1.75, 2.25]
    box: {center: [4.25, 2.0, 0.0], size: [8.5, 0.5, 2.0]}
  - name: end_wall       # x in [9.5, 10], y in [0, 4]
    box: {center: [9.75, 2.0, 0.0], size: [0.5, 4.0, 2.0]}
