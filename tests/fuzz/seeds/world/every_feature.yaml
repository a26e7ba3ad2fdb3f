# Fuzz seed: every key of the world format (worlds/README.md) in one world.
name: every_feature
robot_radius: 0.25
solvable: true
bounds: {min: [-10, -10, 0], max: [30, 20, 6]}
obstacles:
  - name: box_mesh
    mesh: {file: meshes/unit_box.obj, scale: [1, 2, 0.5]}
    position: [5, 5, 0]
    rotation_rpy_deg: [0, 0, 30]
  - mesh: {file: meshes/pillar.ply, scale: 0.5}
    position: [12, 2, 0]
  - mesh: {file: meshes/rock.stl}
    position: [20, 15, 1]
  - mesh: {file: meshes/sealed_shell.obj, scale: 0.2}
    position: [25, 1, 0]
  - box: {size: [2, 1, 3]}
    position: [8, 12, 1.5]
  - sphere: {radius: 0.5}
    position: [14, 9, 1]
  - cylinder: {radius: 0.3, height: 5}
    position: [3, 15, 2.5]
    rotation_rpy_deg: [90, 0, 0]
moving_obstacles:
  - name: shuttle
    sphere: {radius: 0.5}
    rotation_rpy_deg: [0, 0, 45]
    motion: {type: back_and_forth, from: [5, 1, 1.2], to: [5, 9, 1.2], speed: 1.0}
  - box: {size: [0.8, 0.8, 0.8]}
    motion: {type: circle, center: [10, 5, 1.2], radius: 2.0, period: 10.0, phase_deg: 90}
  - cylinder: {radius: 0.4, height: 2}
    motion: {type: circle, center: [18, 5, 1.2], radius: 1.0, speed: 0.5}
  - mesh: {file: meshes/unit_box.obj, scale: 0.3}
    motion: {type: waypoint_loop, waypoints: [[15, 1.5, 1.2], [15, 8.5, 1.2], [16, 8, 2]], speed: 0.8}
queries:
  - name: across
    start: [-9, -9, 1.2]
    goal: [29, 19, 1.2]
    robot_radius: 0.2
  - name: up
    start: [0, 0, 0.5]
    goal: [0, 0, 5.5]
