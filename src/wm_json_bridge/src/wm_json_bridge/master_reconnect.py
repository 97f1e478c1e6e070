"""Re-registers a rospy node's topics and services with a restarted roscore (rospy glue).

ROS 1 nodes register with the master once; a roscore restarted mid-run knows none of them, so
no new connection is ever made. A daemon thread polls the master (wall time: sim time stops with
it) and, when it is up but does not know this node, registers every publication, subscription and
service again and hands the subscriptions their publishers, through this node's own slave API.
Parameters are not restored. The C++ twin is spatial_change_detection/master_reconnect.h.
"""

import threading
import time
import xmlrpc.client

import rosgraph
import rospy

SERVICE_REFRESH_CHECKS = 5  # services are looked up every this many checks


class MasterReconnect:
    def __init__(self, period_s=1.0):
        self.period_s = period_s
        self.reconnections = 0
        self._services = {}  # name -> rosrpc URI, as the last master had them
        self._thread = threading.Thread(target=self._run, name="master_reconnect", daemon=True)
        self._thread.start()

    def _run(self):
        checks = 0
        while not rospy.is_shutdown():
            time.sleep(self.period_s)
            try:
                checks = self._check(checks)
            except (OSError, xmlrpc.client.Error, rosgraph.masterapi.Error) as e:
                rospy.logdebug("master_reconnect: %s", e)

    def _check(self, checks):
        me = rospy.get_name()
        master = rosgraph.Master(me)
        if not master.is_online():
            return checks  # down: wait for it
        try:
            master.lookupNode(me)
            if checks % SERVICE_REFRESH_CHECKS == 0:
                self._remember_services(master, me)
            return checks + 1
        except rosgraph.masterapi.Error:
            pass
        rospy.logwarn("%s: the master does not know this node (roscore restarted?): registering again", me)
        self._register_again(master, me)
        self.reconnections += 1
        rospy.logwarn("%s: registered again with the new master (%d time(s)); parameters set since its start "
                      "are lost", me, self.reconnections)
        return checks

    def _remember_services(self, master, me):
        _pubs, _subs, services = master.getSystemState()
        for name, providers in services:
            if me in providers and name not in self._services:
                self._services[name] = master.lookupService(name)

    def _register_again(self, master, me):
        api = rospy.get_node_uri()
        node = xmlrpc.client.ServerProxy(api)
        _c, _m, pubs = node.getPublications(me)
        _c, _m, subs = node.getSubscriptions(me)
        for topic, type_ in pubs:
            master.registerPublisher(topic, type_, api)
        for name, uri in self._services.items():
            master.registerService(name, uri, api)
        for topic, type_ in subs:
            publishers = master.registerSubscriber(topic, type_, api)
            node.publisherUpdate("/master", topic, publishers)  # as the master would tell us
