# coexplore simulation parameters: the paper's set-up (Wang et al., ISER 2018, Sec. 6).
# Units are SI; every key is optional (the values below are the defaults). Unknown keys are errors.
sim:
  time_step_s: 0.05        # fixed simulation step
  sensor_rate_hz: 10       # laser and camera frame rate
  time_limit_s: 900        # a run stops here at the latest
  stop_progress: 0.99      # also stop once this fraction is observed (the last cells are mostly
                           # ones no sensor resolves from a reachable pose; T95 is unaffected)
ugv:
  radius_m: 0.3
  safety_margin_m: 0.15    # added to the radius for planning: the body never touches a cell
  max_speed_mps: 1.0
  max_accel_mps2: 1.0
  laser_range_m: 6.0
  laser_resolution_deg: 0.5
  replan_period_s: 2.0     # regular replanning; also on arrival, lost target, unsafe trajectory
  uav_claim_radius_m: 2.0  # frontier-A cells this close to the UAV's target are left to the UAV
  allocation_fraction: 0.9 # trajectory time allocation: trapezoid at this fraction of speed and acceleration
  max_piece_duration_s: 1.0  # Bernstein pieces longer than this are split (0: one piece per corridor box)
  field_solver: direct     # direct: multifrontal nested dissection, fronts kept between plans (exact to 1e-4931); auto: multigrid-corrected SOR where multigrid resolves the field, else direct; multigrid; sor: SOR alone
uav:
  altitude_m: 2.0
  max_speed_mps: 1.4
  max_accel_mps2: 2.0
  fov_x_deg: 60
  fov_y_deg: 60
  replan_period_s: 1.0
  primitive_duration_s: 1.0  # tau of one motion primitive (tree of depth 2: a 2 s horizon)
  saturate_primitive_speed: true  # a primitive over the speed limit ends at the limit (the nearest velocity
                           # within it; false: trimmed, the paper's Fig. 3). With 2 m/s^2 levels over 1 s the
                           # trimmed tree flies at 1 m/s per axis at most (README)
  commit_s: 0.5            # without --airspace-free: fly on over unknown cells beyond the first 0.5 s + 0.1 s when a
                           # stop from there stays over seen cells; replan every 0.5 s then (0: only over seen cells)
  accel_weight: 0.05       # R = r I in Eq. cost (the paper gives no value)
  time_weight: 1.0         # rho in Eq. cost
  ugv_claim_radius_m: 3.0  # frontier-A cells this close to the UGV's target are left to the UGV
  weight_frontier_b: 0.89  # Eq. UAV_info_gain: weight of a frontier-B cell (obstacle top next to unknown)
  weight_frontier_a: 0.1   # ... of a frontier-A cell (free next to unknown)
  weight_unknown: 0.15     # ... of an unknown cell. The paper: 0.01; 0.15 gives faster teams and a
                           # faster UAV alone on all four environments (seeds 1-6, see README)
  allocation_fraction: 0.9 # minimum-jerk time allocation: trapezoid at this fraction of speed and acceleration
  global_rate_factor: 3    # fly to the best global frontier target also when it gains 3 times more per second
                           # than the best primitive (0: the paper, global only when no primitive gains)
  height_aware_prediction: false  # true: predict what a pose sees (and give up on cells as hopeless)
                           # with the cells' expected surface heights: a top close below the camera
                           # is seen in a narrow strip. Helps on 2D maps with thick walls
                           # (turtlebot3_world); slower teams on the generated worlds (README)
  unseen_obstacle_height_m: 1.0  # expected height of an obstacle only the laser has seen (with the above)
  raise_missed_tops: true  # a cell missed where the ground was in view, but such a top not, is taken for a top:
                           # the UAV comes near enough to see it instead of giving it up (docs/design.md)
  hidden_floor_misses_occluded: false  # (off: docs/experiments.md) a cell expected at its neighbours' top, missed where that top was in
                           # view but a known obstacle hid the floor: an occluded miss (a narrow corridor's floor)
team:
  ground_frontiers_to_ugv: true  # the paper's split: every frontier-A cell the UGV can drive to gives
                           # the UAV no gain (false: only those within uav.ugv_claim_radius_m of the
                           # UGV's target). Both claim radii apply either way.
  region_rate_targets: true  # the UAV's global target: the unknown region it would clear fastest
                           # (gain / (flight + sweep of its area)), not the best single footprint per
                           # metre; the UGV's laser clears small pockets on its way (README)
  laser_preview_m: 3.0     # the UAV leaves to the UGV the cells its laser is expected to see from its
                           # trajectory over the next 3 m (0: off); the UAV would see them only a
                           # little earlier (README)
  laser_preview_unknown_m: 3.0  # ... the preview's rays stop after this much unknown space
  far_from_ugv_gain: 1.0   # the UAV's gains weigh 1 + this x min(d / far_from_ugv_distance_m, 1), d the
                           # UGV's driving distance to the cell; obstacle tops weigh 1 (0: off; README)
  far_from_ugv_distance_m: 8.0  # ... the distance at which the weight saturates
  same_kind_claim_radius_m: 3.0  # several vehicles of a kind: each leaves to the others what lies this close
                           # to their targets (UGVs: frontier cells; UAVs: gains)
  uav_altitude_step_m: 0.5 # several UAVs: the k-th (from 0) flies k times this above uav.altitude_m
  ugv_partition: false     # several UGVs: each frontier-A cell is the nearest UGV's by driving over
                           # known free cells; a UGV plans to its own cells first (README)
  uav_partition: true      # several UAVs: a cell nearer (straight line) to another UAV gives a UAV no
                           # gain, unless that leaves it without a target (README)
  parallel_planning: true  # the planning calls (and in the simulator each laser scan) run their
                           # independent halves on a second thread (the same decisions either way;
                           # false: one thread)
outdoor:                   # the outdoor site of Sec. 6.1
  ugv_max_speed_mps: 0.5
  camera_footprint_m: 2.0
