# Where real impacts pay (scripts/contact_value_study.py): a 3D hairpin duct. Two decks 1.5 m wide
# (y in [0, 1.5]) and 1.5 m high, stacked in z (lower deck z in [0, 1.5], upper deck z in [2, 3.5]), split by a
# slab z in [1.5, 2] for x in [0, 8.5] and joined by a 1 m riser at x in [8.5, 9.5] in front of an end wall.
# Start at rest in the lower deck, goal at rest above it in the upper deck: the collision-free way brakes from
# velocity.max before the end wall and climbs; the collision-inclusive way bounces off the end wall.
# Walls are 0.5 m boxes that overlap at the seams (the duct is sealed).
bounds: {min: [-0.5, -0.5, -0.5], max: [10, 2, 4]}
obstacles:
  - name: floor          # z in [-0.5, 0]
    box: {center: [4.75, 0.75, -0.25], size: [10.5, 2.5, 0.5]}
  - name: roof           # z in [3.5, 4]
    box: {center: [4.75, 0.75, 3.75], size: [10.5, 2.5, 0.5]}
  - name: side_left      # y in [-0.5, 0]
    box: {center: [4.75, -0.25, 1.75], size: [10.5, 0.5, 4.5]}
  - name: side_right     # y in [1.5, 2]
    box: {center: [4.75, 1.75, 1.75], size: [10.5, 0.5, 4.5]}
  - name: back_cap       # x in [-0.5, 0]
    box: {center: [-0.25, 0.75, 1.75], size: [0.5, 2.5, 4.5]}
  - name: end_wall       # x in [9.5, 10]
    box: {center: [9.75, 0.75, 1.75], size: [0.5, 2.5, 4.5]}
  - name: slab           # x in [0, 8.5], z in [1.5, 2]
    box: {center: [4.25, 0.75, 1.75], size: [8.5, 2.5, 0.5]}
