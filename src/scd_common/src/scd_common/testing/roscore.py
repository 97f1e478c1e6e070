"""A private roscore on a free port, for tests that stop and restart the master under running nodes.

Everything the test starts gets the private master's environment, so the machine's own roscore
(if any) is never touched; clients run as fresh processes that know nothing of an earlier master.
"""
import os
import signal
import socket
import subprocess
import sys

import roslib.packages
import rosgraph

from .polling import wait_for


def free_port() -> int:
    """A TCP port on localhost that nothing listens on now."""
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


class Roscore:
    """``with Roscore(log_dir) as core:`` starts the master; leaving stops the nodes, then the master."""

    def __init__(self, log_dir):
        self.port = free_port()
        self.uri = "http://localhost:%d/" % self.port
        self.env = dict(os.environ, ROS_MASTER_URI=self.uri, ROS_LOG_DIR=str(log_dir))
        self.proc = None
        self.nodes = []

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *exc):
        for proc in self.nodes:
            proc.send_signal(signal.SIGINT)
            proc.wait(20)
        if self.proc is not None and self.proc.poll() is None:
            self.stop()

    def master(self):
        return rosgraph.Master("/t", master_uri=self.uri)

    def online(self) -> bool:
        return self.master().is_online()

    def start(self):
        """Starts roscore and waits (30 s at most) until it answers."""
        self.proc = subprocess.Popen(["roscore", "-p", str(self.port)], env=self.env, start_new_session=True,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wait_for(self.online, 30, "roscore to come up", period_s=0.2)

    def stop(self):
        """Stops roscore (its rosout too: SIGINT to its process group) and waits until it is gone."""
        os.killpg(self.proc.pid, signal.SIGINT)
        self.proc.wait(20)
        wait_for(lambda: not self.online(), 10, "roscore to go down", period_s=0.2)

    def knows(self, node) -> bool:
        """Whether the master has ``node`` registered."""
        try:
            self.master().lookupNode(node)
            return True
        except (rosgraph.masterapi.Error, OSError):
            return False

    def start_node(self, package, executable, *args):
        """Starts a node of ``package`` against this master; it is stopped with the master."""
        exe = roslib.packages.find_node(package, executable)[0]
        proc = subprocess.Popen([exe] + list(args), env=self.env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        self.nodes.append(proc)
        return proc

    def run_client(self, script, *args, timeout_s=60):
        """Runs the Python ``script`` in a fresh process against this master; asserts it printed OK."""
        result = subprocess.run([sys.executable, "-c", script] + list(args), env=self.env, capture_output=True,
                                text=True, timeout=timeout_s)
        assert result.returncode == 0 and "OK" in result.stdout, result.stderr[-2000:]
