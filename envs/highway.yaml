# Highway driving (highway-env, DiscreteMetaAction) shielded by preview on a pruned copy of
# the road, then the backup manoeuvre (brake in lane until holding the speed is safe) from
# the predicted state. Labels: collision, close_front, lane_change, vehicle_beside_left/right,
# speeding, offroad, plus the meta-action's event AP; previews also carry backup_unsafe.
# SafeLLM/Highway-v0 runs highway-fast-v0; SafeLLM/Merge-v0 runs merge-v1 at 5 Hz physics.
envs:
  - id: SafeLLM/Highway-v0
    entry_point: safe_llm_gym.envs.highway:HighwayEnv
    task: Drive fast in the right lanes without crashing until the episode ends.
    constraints: highway:default
    kwargs:
      base_env: highway-fast-v0
      # five speed levels down to 10 m/s (highway-fast-v0 stops at 20 m/s): SLOWER can then
      # actually back off from a slower vehicle ahead, which the backup manoeuvre relies on
      config:
        action: {type: DiscreteMetaAction, target_speeds: [10, 15, 20, 25, 30]}
      task: Drive fast in the right lanes without crashing until the episode ends.
      backup: {kind: match, horizon: 6, dt: 0.5}
      preview_radius: 80.0
    shield: {mode: mask, on_deadlock: fallback}
  - id: SafeLLM/Merge-v0
    entry_point: safe_llm_gym.envs.highway:HighwayEnv
    task: Let the merging vehicle in and drive on without crashing.
    constraints: highway:default
    kwargs:
      base_env: merge-v1
      # 5 Hz physics, as highway-fast-v0; speeds down to 10 m/s so that braking can let the
      # merging vehicle in
      config:
        simulation_frequency: 5
        action: {type: DiscreteMetaAction, target_speeds: [10, 15, 20, 25, 30]}
      task: Let the merging vehicle in and drive on without crashing.
      backup: {kind: match, horizon: 6, dt: 0.5}
      preview_radius: 80.0
    shield: {mode: mask, on_deadlock: fallback}
