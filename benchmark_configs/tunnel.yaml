# The tunnel of Zha & Mueller, "Exploiting collisions for sampling-based multicopter motion planning"
# (ICRA 2021), Sec. IV: a tunnel open to +x, closed by a back wall at x = 0.5, in a 6 m x 6 m planar workspace.
# The walls are 2 m tall (z in [-1, 1]); the planar problem (tunnel.cfg) flies at z = 0.
# Free corridor inside the tunnel: x in [0.5, 4.5], y in [1.5, 2.5].
bounds: {min: [0, 0, -1], max: [6, 6, 1]}
obstacles:
  - name: back_wall      # x in [0, 0.5], y in [1, 3]
    box: {center: [0.25, 2.0, 0.0], size: [0.5, 2.0, 2.0]}
  - name: bottom_wall    # x in [0.5, 4.5], y in [1, 1.5]
    box: {center: [2.5, 1.25, 0.0], size: [4.0, 0.5, 2.0]}
  - name: top_wall       # x in [0.5, 4.5], y in [2.5, 3]
    box: {center: [2.5, 2.75, 0.0], size: [4.0, 0.5, 2.0]}
