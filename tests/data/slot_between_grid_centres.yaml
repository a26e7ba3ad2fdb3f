# A wall with one slot whose free band for the robot's centre (y in [5.11, 5.165] m) lies
# between the cell centres of the BEL planner's grids at 2, 1 and 1/2 robot radii: only a
# finer grid sees it. A planner that trusted those grids would call this world infeasible.
name: slot_between_grid_centres
robot_radius: 0.3
bounds: {min: [0, 0, 0], max: [10, 10, 2]}
obstacles:
  - box: {size: [0.2, 4.81, 2]}
    position: [5, 2.405, 1]
  - box: {size: [0.2, 4.535, 2]}
    position: [5, 7.7325, 1]
queries:
  - {name: through_slot, start: [2, 2, 1], goal: [8, 2, 1]}
