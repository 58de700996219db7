# The U-turn scene after Zha & Mueller (ICRA 2021), Sec. V, planar: a central wall splits the 6 m x 4 m
# workspace into a lower and an upper half, joined only by a 1 m gap between the wall's end (x = 4.5) and a
# back wall (x = 5.5). A vehicle going from the lower half to the upper one must pass the gap and turn around;
# a collision-inclusive trajectory may bounce off the back wall instead of braking before it.
# The walls are 2 m tall (z in [-1, 1]); the planar problem (gap.cfg) flies at z = 0.
bounds: {min: [0, 0, -1], max: [6, 4, 1]}
obstacles:
  - name: central_wall   # x in [0, 4.5], y in [1.75, 2.25]
    box: {center: [2.25, 2.0, 0.0], size: [4.5, 0.5, 2.0]}
  - name: back_wall      # x in [5.5, 6], y in [0, 4]
    box: {center: [5.75, 2.0, 0.0], size: [0.5, 4.0, 2.0]}
