# Example calibration (phase 3 output format): ee_link -> camera_link.
# translation [m], rotation quaternion (x, y, z, w); rpy [rad] is for reading only (ignored on load).
# A nominal mount 5 cm ahead of the flange, camera looking along the tool's x axis.
parent_frame: ee_link
child_frame: camera_link
translation: [0.05, 0.0, 0.03]
rotation: [0.0, 0.0, 0.0, 1.0]
rpy: [0.0, 0.0, 0.0]
residuals_mm: []
rms_residual_mm: 0.0
