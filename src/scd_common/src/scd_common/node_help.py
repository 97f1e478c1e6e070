"""`--help` for the rospy nodes, answered before rospy.init_node: that call waits for a master
forever, so without this a user's `rosrun ... --help` hangs with no word."""
import sys


def exit_if_help(package, node, summary, argv=None):
    """Prints the usage and exits 0 when the command line (remappings aside) asks for help."""
    args = [a for a in (sys.argv if argv is None else argv)[1:] if ":=" not in a]
    if "-h" not in args and "--help" not in args:
        return
    print(f"usage: rosrun {package} {node} [name:=new_name] [_param:=value] [__name:=node_name]\n"
          f"{summary.strip()}\n"
          "A ROS node: it needs a ROS master (roscore). Parameters, topics and services:\n"
          f"$(rospack find {package})/README.md")
    sys.exit(0)
