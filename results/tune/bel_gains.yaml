# bel gains fitted by Ceres (limbic tune: bounded Levenberg-Marquardt,
# central differences of the simulated flights) on takeoff,square: cost 0.00756592 -> 0.0074467, RMSE 0.115204 -> 0.115183 m, 30 iterations, NO_CONVERGENCE.
# Schema: control/belbic_controller.h. Reproduce from the repository root with:
#   limbic tune --controller bel --scenario takeoff,square --init control/config/bel_handset_gains.yaml --max-iterations 30 --effort-weight 0.001 --out results/tune/bel_gains.yaml
controller: bel
position_xy: {kp: 8.671538981455107, ki: 0.01, kd: 10.29976251727165, integral_limit_ms: 2.0, max_tilt_deg: 30}
altitude: {k1: 13.869732262136651, k2: 0.01, k3: 4.128604836344617, k4: 14.107397113390014, k5: 0.2473338491977552, k6: 4.186066179036181, k7: 0.012286920438611584, kv: 0.00074, kw: 0.0015, integral_limit: 4.0}
roll: {k1: 1.949865488580298, k2: 0.038915308610530754, k3: 0.24207624487037696, k4: 5.723075271096854, k5: 1, k6: 0.5474932425818524, k7: 0.9296369564731116, kv: 0.13, kw: 0.26, integral_limit: 0.5}
pitch: {k1: 1.949865488580298, k2: 0.038915308610530754, k3: 0.24207624487037696, k4: 5.723075271096854, k5: 1, k6: 0.5474932425818524, k7: 0.9296369564731116, kv: 0.13, kw: 0.26, integral_limit: 0.5}
yaw: {k1: 0.3, k2: 0.05, k3: 0.12, k4: 0.45, k5: 0.075, k6: 0.18, k7: 0.5, kv: 50.0, kw: 10.0, integral_limit: 0.5}
fit:
  scenarios:
    - takeoff
    - square
  max_iterations: 30
  effort_weight: 0.001
  relative_step: 0.001
  init: control/config/bel_handset_gains.yaml
  iterations: 30
  termination: NO_CONVERGENCE
  initial_cost: 0.0075659179026184879
  final_cost: 0.0074467022743473334
