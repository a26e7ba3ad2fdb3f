# BELBIC gains (schema in control/belbic_controller.h), Algorithm 1 of the seed.
# Per inner axis: k1..k3 weight (e, ∫e, ė) into the sensory input SI (eq. 2.16), k4..k6 into the
# emotional signal ES (eq. 2.17); kv and kw are the amygdala and orbitofrontal learning rates.
# Units as for the PID: ES and the model output are in N (altitude) or N·m (roll, pitch, yaw).
# Outer loop (not BEL): a PID plus acceleration feed-forward giving the desired roll/pitch.
# Hand-set, not fitted: k4..k6 and the outer loop are the hand-tuned PID's gains
# (pid_handset_gains.yaml). The Ceres fit made like the default PID's,
#   limbic tune --controller bel --scenario takeoff,square,uncertainty --init control/config/bel_gains.yaml
#               --fix altitude.k2,altitude.k5 --effort-weight 1e-3 --report results/tune/bel_report.json
# lowers the tuning cost 0.00370 -> 0.00346 (square RMSE 0.0191 -> 0.0126 m), but the fitted
# BELBIC tips past 60° after the held-out disturbance scenario's pitch pulse, so these stay.
controller: bel
position_xy: {kp: 4.0, ki: 0.3, kd: 5.0, integral_limit_ms: 2.0, max_tilt_deg: 30}
altitude: {k1: 16.0, k2: 0.5, k3: 5.0, k4: 16.0, k5: 0.5, k6: 5.0, kv: 0.002, kw: 0.001, integral_limit: 4.0}
roll: {k1: 2.0, k2: 0.2, k3: 0.3, k4: 2.0, k5: 0.2, k6: 0.3, kv: 0.2, kw: 1.0, integral_limit: 0.5}
pitch: {k1: 2.0, k2: 0.2, k3: 0.3, k4: 2.0, k5: 0.2, k6: 0.3, kv: 0.2, kw: 1.0, integral_limit: 0.5}
yaw: {k1: 0.3, k2: 0.05, k3: 0.12, k4: 0.3, k5: 0.05, k6: 0.12, kv: 50.0, kw: 10.0, integral_limit: 0.5}
