"""Simulated RGB-D recordings of the STAMINA kitting supermarket (ROS-free core).

Modules: ``geometry`` (rigid transforms), ``catalog`` (STAMINA object sizes), ``scene`` (scene
YAML -> boxes + ground truth), ``camera`` (pinhole model and box ray casting), ``noise`` (depth
sensor noise), ``trajectory`` (arm sweep and aisle pass), ``scenario`` (frames of a recording).
Only ``bag_writer`` imports ROS.
"""
