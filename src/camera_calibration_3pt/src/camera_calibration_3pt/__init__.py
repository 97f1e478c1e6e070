"""Three-phase ee_link -> camera_link calibration (SPEC §4). ``solver`` and ``files`` are ROS-free."""
