# belbic_pid_es gains fitted by Ceres (limbic tune: bounded Levenberg-Marquardt,
# central differences of the simulated flights) on takeoff,square: cost 0.0075805 -> 0.00738473, RMSE 0.114941 -> 0.114689 m, 13 iterations, CONVERGENCE.
# Schema: control/belbic_controller.h. Reproduce from the repository root with:
#   limbic tune --controller belbic_pid_es --scenario takeoff,square --init control/config/belbic_pid_es_handset_gains.yaml --max-iterations 30 --effort-weight 0.001 --out results/tune/belbic_pid_es_gains.yaml
controller: belbic_pid_es
position_xy: {kp: 20, ki: 2.0440516678020977, kd: 16.587015338105214, integral_limit_ms: 2.0, max_tilt_deg: 30}
altitude: {k1: 13.416818930844913, k2: 0.01, k3: 3.990299040555706, k4: 14.047324101797104, k5: 2.5412901951478264, k6: 4.654261204356342, kv: 0.002, kw: 0.001, integral_limit: 4.0}
roll: {k1: 1.638227046241056, k2: 0.01, k3: 0.23941165760741728, k4: 4.46665511367593, k5: 1, k6: 0.43417613444180364, kv: 0.2, kw: 1.0, integral_limit: 0.5}
pitch: {k1: 1.638227046241056, k2: 0.01, k3: 0.23941165760741728, k4: 4.46665511367593, k5: 1, k6: 0.43417613444180364, kv: 0.2, kw: 1.0, integral_limit: 0.5}
yaw: {k1: 0.3, k2: 0.05, k3: 0.12, k4: 0.3, k5: 0.05, k6: 0.12, kv: 50.0, kw: 10.0, integral_limit: 0.5}
fit:
  scenarios:
    - takeoff
    - square
  max_iterations: 30
  effort_weight: 0.001
  relative_step: 0.001
  init: control/config/belbic_pid_es_handset_gains.yaml
  iterations: 13
  termination: CONVERGENCE
  initial_cost: 0.0075805010114739146
  final_cost: 0.0073847282649683547
