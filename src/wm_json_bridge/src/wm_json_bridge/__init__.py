"""World Model (JSON scene graph) tools and the inconsistency -> World Model update bridge.

Everything in this package except ``ros_node`` is ROS-free and testable without a master.
"""
