"""Evaluation bench of the spatial change detection (issue 5, SPEC section 7).

ROS-free core (geometry, ground truth, matching and scoring, reports) plus a driver that runs the
real pipeline's command-line tools (scenario_sim, build_octree, detect, pcd_change_detector).
"""
