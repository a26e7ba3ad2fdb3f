# A world with one bad field value: `limbic world` must exit 2 naming the file and the field.
bounds: {min: [0, 0, 0], max: [10, 10, 5]}
moving_obstacles:
  - sphere: {radius: 0.5}
    motion: {type: zigzag, speed: 1.0}
queries:
  - {name: q, start: [1, 1, 1], goal: [9, 9, 1]}
