"""Operator tools for placing the searchable space and free/occupied regions in RViz.

The modules without ``_node`` in their name are ROS-free (no rospy) and are tested without a master.
"""
