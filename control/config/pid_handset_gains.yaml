# The hand-tuned cascaded PID gains shipped before the Ceres fit; kept as the documented start
# of `limbic tune` that produced pid_gains.yaml (see its header). Schema: control/pid_controller.h.
# That fit holds altitude.ki here (--fix): freed, the fit raises it to 2.3 for the adverse plant
# and the 1 m take-off step then overshoots by 2.4 cm through integral wind-up for over a second.
# Outer loop: desired horizontal acceleration [m/s²] from X/Y errors.
# Inner loops: U1 correction [N] from the altitude error [m]; U2..U4 [N·m] from angle errors [rad].
controller: pid
position_xy: {kp: 4.0, ki: 0.3, kd: 5.0, integral_limit_ms: 2.0, max_tilt_deg: 30}
altitude: {kp: 16.0, ki: 0.5, kd: 5.0, integral_limit: 4.0}
roll: {kp: 2.0, ki: 0.2, kd: 0.3, integral_limit: 0.5}
pitch: {kp: 2.0, ki: 0.2, kd: 0.3, integral_limit: 0.5}
yaw: {kp: 0.3, ki: 0.05, kd: 0.12, integral_limit: 0.5}
