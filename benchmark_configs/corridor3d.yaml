# A narrow 3D corridor with a bend: a 1 m x 1 m square duct that runs 4 m along +x from a closed back end
# (x = 0) to the bend cell x in [4, 5], then turns 90 degrees up (+z) and rises 3 m to a closed top
# (z = 4). The walls are 0.2 m thick boxes that overlap at every seam, so the duct is sealed: the only way
# from the first leg to the second is round the bend. A vehicle flying along +x may hit the outer wall of the
# bend (bend_wall, x in [5, 5.2]) and bounce up instead of braking before it, or bounce off the other walls.
# Free space inside the duct (the vehicle's centre keeps a further 0.1 m from every wall):
#   first leg   x in [0, 5], y in [0, 1], z in [0, 1]   (x in [4, 5] is the bend cell)
#   second leg  x in [4, 5], y in [0, 1], z in [1, 4]
# Side view (x to the right, z up; the duct is 1 m deep in y, closed by side walls at y in [-0.2, 0] and
# [1, 1.2]):
#
#   z 4.2        +--------+   top_cap
#                |        |
#                |        |   inner_wall x in [3.8, 4] | bend_wall x in [5, 5.2]
#     1.2 +------+        |   ceiling, ends at x = 4
#         |  S  ->        |
#       0 +---------------+   floor; back_cap closes x = 0
#        x -0.2   3.8 4   5 5.2
bounds: {min: [-0.5, -0.5, -0.5], max: [5.5, 1.5, 4.5]}
obstacles:
  - name: floor          # z in [-0.2, 0] under the whole first leg and the bend cell
    box: {center: [2.5, 0.5, -0.1], size: [5.4, 1.4, 0.2]}
  - name: ceiling        # z in [1, 1.2] over the first leg up to the bend (x in [-0.2, 4])
    box: {center: [1.9, 0.5, 1.1], size: [4.2, 1.4, 0.2]}
  - name: back_cap       # x in [-0.2, 0]: closes the first leg behind the start
    box: {center: [-0.1, 0.5, 0.5], size: [0.2, 1.4, 1.4]}
  - name: bend_wall      # x in [5, 5.2], z in [-0.2, 4.2]: the outer wall of the bend and of the second leg
    box: {center: [5.1, 0.5, 2.0], size: [0.2, 1.4, 4.4]}
  - name: inner_wall     # x in [3.8, 4], z in [1, 4.2]: the inner wall of the second leg
    box: {center: [3.9, 0.5, 2.6], size: [0.2, 1.4, 3.2]}
  - name: top_cap        # z in [4, 4.2]: closes the second leg above the goal
    box: {center: [4.5, 0.5, 4.1], size: [1.4, 1.4, 0.2]}
  - name: side_low_leg1  # y in [-0.2, 0] along the first leg, z in [-0.2, 1.2]
    box: {center: [2.5, -0.1, 0.5], size: [5.4, 0.2, 1.4]}
  - name: side_low_leg2  # y in [-0.2, 0] along the second leg, x in [3.8, 5.2], z in [-0.2, 4.2]
    box: {center: [4.5, -0.1, 2.0], size: [1.4, 0.2, 4.4]}
  - name: side_high_leg1 # y in [1, 1.2] along the first leg
    box: {center: [2.5, 1.1, 0.5], size: [5.4, 0.2, 1.4]}
  - name: side_high_leg2 # y in [1, 1.2] along the second leg
    box: {center: [4.5, 1.1, 2.0], size: [1.4, 0.2, 4.4]}
