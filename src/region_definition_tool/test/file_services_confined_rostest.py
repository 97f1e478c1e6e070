#!/usr/bin/env python3
"""rostest: the tools' FilePath services reach only files inside their ~file_dir."""
import os
import unittest

import rospy
import rostest
from scd_msgs.srv import FilePath

# region_tool has an explicit ~file_dir, searchable_space_tool the default (the directory of ~file).
TOOLS = ("/region_tool", "/searchable_space_tool")
SECRET = "precious: true\n"


class FileServicesConfinedTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("file_services_confined_rostest")
        base = rospy.get_param("~dir")
        cls.allowed = os.path.join(base, "allowed")
        cls.outside = os.path.join(base, "outside")
        os.makedirs(cls.allowed, exist_ok=True)
        os.makedirs(cls.outside, exist_ok=True)
        cls.secret = os.path.join(cls.outside, "secret.yaml")
        with open(cls.secret, "w") as f:
            f.write(SECRET)
        os.symlink(cls.secret, os.path.join(cls.allowed, "file_link.yaml"))
        os.symlink(cls.outside, os.path.join(cls.allowed, "dir_link"))
        cls.proxies = {}
        for ns in TOOLS:
            for op in ("save", "load"):
                rospy.wait_for_service(ns + "/" + op, timeout=30)
                cls.proxies[ns, op] = rospy.ServiceProxy(ns + "/" + op, FilePath)

    def call(self, ns, op, path):
        return self.proxies[ns, op](path)

    def assert_refused(self, ns, op, path, why):
        response = self.call(ns, op, path)
        self.assertFalse(response.success, "%s %s %r was accepted" % (ns, op, path))
        self.assertIn(why, response.message)
        with open(self.secret) as f:
            self.assertEqual(f.read(), SECRET, "the file outside was changed")
        self.assertEqual(sorted(os.listdir(self.outside)), ["secret.yaml"], "a file was made outside")

    def test_dot_dot_is_refused(self):
        for ns in TOOLS:
            self.assert_refused(ns, "save", "../outside/new.yaml", "'..'")
            self.assert_refused(ns, "load", "../outside/secret.yaml", "'..'")
            self.assert_refused(ns, "save", "sub/../x.yaml", "'..'")

    def test_absolute_path_outside_is_refused(self):
        for ns in TOOLS:
            self.assert_refused(ns, "save", os.path.join(self.outside, "new.yaml"), "outside the allowed directory")
            self.assert_refused(ns, "save", self.secret, "outside the allowed directory")
            self.assert_refused(ns, "load", "/etc/hostname", "outside the allowed directory")

    def test_symlinks_out_are_refused(self):
        for ns in TOOLS:
            self.assert_refused(ns, "save", "file_link.yaml", "outside the allowed directory")
            self.assert_refused(ns, "load", "file_link.yaml", "outside the allowed directory")
            self.assert_refused(ns, "save", "dir_link/new.yaml", "outside the allowed directory")

    def test_paths_inside_are_accepted_and_the_node_keeps_serving(self):
        for ns in TOOLS:
            name = ns.strip("/") + "_copy.yaml"
            self.assert_refused(ns, "save", "../x.yaml", "'..'")
            response = self.call(ns, "save", name)  # relative: inside file_dir
            self.assertTrue(response.success, response.message)
            self.assertTrue(os.path.isfile(os.path.join(self.allowed, name)))
            response = self.call(ns, "load", os.path.join(self.allowed, name))  # absolute, inside
            self.assertTrue(response.success, response.message)
            response = self.call(ns, "save", "")  # the ~file default
            self.assertTrue(response.success, response.message)


if __name__ == "__main__":
    rostest.rosrun("region_definition_tool", "file_services_confined", FileServicesConfinedTest)
