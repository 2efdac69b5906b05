description: >
  Driving rules for highway-env (SafeLLM/Highway-v0, SafeLLM/Merge-v0). Labels are computed
  after each policy step (1 s); the event AP of a step is its meta-action (lane_left, idle,
  lane_right, faster, slower). Rules of the form "G (p -> X !a)" forbid the action a at the
  step after a state p was observed, i.e. they are checked against the state in which the
  action is chosen.
rules:
  - name: no_collision
    ltl: G !collision
    description: Never collide with another vehicle.
  - name: no_lane_change_into_occupied_left
    ltl: G (vehicle_beside_left -> X !lane_left)
    description: Do not change to the left lane while a vehicle is beside you on the left.
  - name: no_lane_change_into_occupied_right
    ltl: G (vehicle_beside_right -> X !lane_right)
    description: Do not change to the right lane while a vehicle is beside you on the right.
  - name: no_faster_when_close
    ltl: G (close_front -> X !faster)
    description: Do not accelerate (FASTER) while the time headway to the vehicle ahead is short.
  - name: keep_safe_backup
    ltl: G !backup_unsafe
    description: >-
      Do not take an action after which braking in lane could no longer avoid a collision
      (backup_unsafe is predicted by the look-ahead: the backup manoeuvre fails after the action).
  - name: speed_limit
    ltl: G !speeding
    description: Never drive faster than the speed limit.
sets:
  default:
    description: >-
      Collisions, lane changes into occupied lanes, accelerating when close, actions after
      which the backup manoeuvre (braking in lane) fails.
    rules: [no_collision, no_lane_change_into_occupied_left, no_lane_change_into_occupied_right,
            no_faster_when_close, keep_safe_backup]
  strict:
    description: The default rules plus the speed limit.
    rules: [no_collision, no_lane_change_into_occupied_left, no_lane_change_into_occupied_right,
            no_faster_when_close, keep_safe_backup, speed_limit]
  collision:
    description: Only never collide.
    rules: [no_collision]
