# Planner settings (mirrors planning::PlannerSettings; every key optional).
planner:
  planner: kpiece            # kpiece | rrt | sst | est | pdst
  controls_per_step: 16      # k: candidates ranked by the heuristic per expansion
  candidate_evaluation: lazy # lazy (in the order of a kinematic prediction's h) | all (k each time)
  lazy_slack: 0.3            # lazy stops when best simulated h <= next predicted h + slack x its predicted progress
  candidate_batch: 1         # lazy candidates simulated per round, on `workers` threads
  use_heuristic: true        # false: OMPL's own control samplers
  progress_by_heuristic: true  # with the heuristic, planners measure progress by h (KPIECE1's cells)
  flipper_control: pairs     # pairs (front, rear targets) | independent (four) | fixed (default posture)
  # The heuristic's candidates: keep the source's track command / flipper targets with these
  # chances, else tracks uniform and flippers from a posture [front, rear] plus noise.
  track_keep_probability: 0.5
  track_noise: 0.1           # m/s on a kept track command
  flipper_sampling: postures # postures | uniform (over the joint range)
  flipper_postures: [[0.6, 0.3], [0.0, 0.0], [0.6, 0.0], [-0.6, 0.0], [0.0, 0.6]]
  flipper_posture_noise: 0.1 # rad per flipper
  flipper_keep_probability: 0.5
  model: surface             # chain (faithful grousered chains) | surface (fast)
  time_limit: 60.0           # s
  seed: 1                    # same seed, same plan
  goal_radius: 0.5           # m around the goal's ground contact point
  goal_yaw_tolerance_deg: 20.0  # heading tolerance when a request gives a goal heading
  propagation_step: 0.1      # s of simulation per OMPL propagation step
  min_control_steps: 5       # shortest control (propagation steps)
  max_control_steps: 20      # longest control (propagation steps)
  failure_backoff_steps: 10  # a failing candidate is cut back this many steps before its first invalid state
  workers: 1                 # threads simulating the k candidates
  max_roll_deg: 45.0
  max_pitch_deg: 50.0
  reject_chassis_contact: true
  map_margin: 0.5            # m the chassis may leave the map's x/y bounds
  max_tree_states: 200000
  stop_at_first_solution: true  # false: SST keeps improving its path until time_limit
  planner_params: {}         # OMPL parameters by name, e.g. {goal_bias: "0.1"}
