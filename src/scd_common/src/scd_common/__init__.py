"""ROS-free helpers shared by the workspace's Python packages (boxes, rotations, atomic writes, PCD)."""
