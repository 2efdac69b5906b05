# PointMaze (gymnasium-robotics, MuJoCo) with the regions of the rescue world.
# The maze is drawn row by row ('#' wall, '.' free; 1 m cells; the centre of the map is the
# origin). Regions are world rectangles [xmin, ymin, xmax, ymax]; the ball's centre decides
# membership. Same layout as envs/rescue.yaml shifted by (-5, -4): the straight line from
# Base to Tool runs through Area1, which reaches up to the shelf.
envs:
  - id: SafeLLM/PointMaze-v0
    entry_point: safe_llm_gym.envs.pointmaze:PointMazeEnv
    task: Reach the Tool store without entering a damaged area.
    constraints: pointmaze:reach_tool
    max_episode_steps: 1000
    kwargs: {scene: rescue}
    shield: {mode: replace, on_deadlock: allow}
  - id: SafeLLM/PointMaze-Rescue-v0
    entry_point: safe_llm_gym.envs.pointmaze:PointMazeGoToEnv
    task: Cover Area1 and Area2
    constraints: pointmaze:cover
    max_episode_steps: 16
    kwargs: {scene: rescue}
    shield: {mode: feedback}

scenes:
  rescue:
    maze:
      - "############"
      - "#.....#....#"
      - "#.....#....#"
      - "#.....#....#"
      - "#..........#"
      - "#...####...#"
      - "#..........#"
      - "#..........#"
      - "#..........#"
      - "############"
    start: [-4.0, 3.0]
    goal: Tool                     # the continuous task's goal region
    targets: [Area1, Area2]        # the Go-to task's regions to cover
    task: Cover Area1 and Area2
    regions:
      Base: [-4.5, -3.5, -3.0, -2.0]
      Tool: [2.5, -3.5, 4.5, -2.0]
      Area1: [-1.5, -4.0, 1.0, -1.0]
      Area2: [2.0, 1.5, 4.5, 3.5]
