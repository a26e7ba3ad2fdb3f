# pid gains fitted by Ceres (limbic tune: bounded Levenberg-Marquardt,
# central differences of the simulated flights) on takeoff,square,uncertainty: cost 0.0034966 -> 0.00340222, RMSE 0.0765212 -> 0.0740662 m, 22 iterations, CONVERGENCE.
# Schema: control/pid_controller.h. Reproduce from the repository root with:
#   limbic tune --controller pid --scenario takeoff,square,uncertainty --init control/config/pid_handset_gains.yaml --fix altitude.ki --max-iterations 50 --effort-weight 0.001 --out control/config/pid_gains.yaml
controller: pid
position_xy: {kp: 20, ki: 0.01, kd: 16.438931260474973, integral_limit_ms: 2.0, max_tilt_deg: 30}
altitude: {kp: 17.48189563477939, ki: 0.5, kd: 4.890157542020523, integral_limit: 4.0}
roll: {kp: 2.5741381995441817, ki: 0.01, kd: 0.4389723450986399, integral_limit: 0.5}
pitch: {kp: 2.5741381995441817, ki: 0.01, kd: 0.4389723450986399, integral_limit: 0.5}
yaw: {kp: 0.3, ki: 0.05, kd: 0.12, integral_limit: 0.5}
