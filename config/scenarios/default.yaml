# The default scenario: the SSPA 2733 ro-ro at Fn 0.21 in quartering regular waves (thesis test 58:
# relative heading 30 deg, omega 0.55 rad/s, mean wave amplitude 2.188 m), with the thesis's 5-DOF unified model
# and its autopilot (c1 0.88, c2 0.85 s) holding the initial heading, at 10 Hz (the demo's lockstep exchange rate).
ship: ../ships/sspa2733_roro.yaml
model: 5dof
control: {mode: autopilot, c1: 0.88, c2_s: 0.85, rate_hz: 10.0}   # rate_hz: commands per second, held between
speed: {froude: 0.21}
heading_deg: 0.0
sea:
  type: regular
  amplitude_m: 2.188
  frequency_rad_s: 0.55
  relative_heading_deg: 30.0
initial: {roll_deg: 0.5}
duration_s: 300.0
time_step_s: 0.05
