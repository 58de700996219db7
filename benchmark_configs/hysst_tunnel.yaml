# The world of OMPL 2.0's multicopter demo (demos/multicopter/MulticopterPlanning.cpp, planner HySST): the three
# tunnel walls of tunnel.yaml in a taller planar workspace (y up to 7 m). The problem (hysst_tunnel.cfg) keeps
# the trajectory in x in [0.5, 6], y in [0, 7] and flies at z = 0.
bounds: {min: [0, 0, -1], max: [6, 7, 1]}
obstacles:
  - name: back_wall      # x in [0, 0.5], y in [1, 3]
    box: {center: [0.25, 2.0, 0.0], size: [0.5, 2.0, 2.0]}
  - name: bottom_wall    # x in [0.5, 4.5], y in [1, 1.5]
    box: {center: [2.5, 1.25, 0.0], size: [4.0, 0.5, 2.0]}
  - name: top_wall       # x in [0.5, 4.5], y in [2.5, 3]
    box: {center: [2.5, 2.75, 0.0], size: [4.0, 0.5, 2.0]}
