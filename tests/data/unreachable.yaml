# A goal inside a closed cage: valid, but no trajectory reaches it.
bounds: {min: [0, 0, -1], max: [6, 6, 1]}
obstacles:
  - name: cage_south
    box: {center: [4, 3.4, 0], size: [2, 0.2, 2]}
  - name: cage_north
    box: {center: [4, 4.6, 0], size: [2, 0.2, 2]}
  - name: cage_west
    box: {center: [3.1, 4, 0], size: [0.2, 1.4, 2]}
  - name: cage_east
    box: {center: [4.9, 4, 0], size: [0.2, 1.4, 2]}
