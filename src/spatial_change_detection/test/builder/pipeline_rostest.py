#!/usr/bin/env python3
"""Bag -> playback + octree builder -> octree file, checked against the bag's ground truth.

Makes a short one-rack arm sweep with scenario_sim (QVGA, 20 frames, seeded sensor noise and
calibration error), plays it through launch/build_octree.launch at 2 cm and runs
octree_truth_iou on the saved tree (IoU of occupied vs object voxels among the *observed*
voxels near the small boxes and the pallet).

Threshold: measured IoU 0.50 for this bag. Below 1: voxels straddling a face are half free
space (rays pass their outer half), and noise (sigma 2-4 mm at 1-1.5 m) plus the 5 mm / 0.3 deg
calibration error move surface points across voxel borders. A misregistration of 4 cm along the
view direction (two voxels) drops the IoU to 0.27, 10 cm to 0.22, so 0.40 passes a correct build
and fails a misplaced one. outside_free: known voxels near, but outside, the objects are free
space in front of them (measured 0.92; a smeared or misplaced map drops it).
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import rospkg
import rostest

WS = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..', '..', '..'))
IOU_MIN = 0.40
OUTSIDE_FREE_MIN = 0.85


def executable(pkg, name):
    """Path of a catkin executable of pkg (devel space)."""
    import catkin.find_in_workspaces as fiw
    found = fiw.find_in_workspaces(['libexec'], project=pkg, path=name, first_match_only=True)
    if not found:
        raise RuntimeError('%s/%s not built' % (pkg, name))
    return found[0]


class BuilderPipelineTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='scd_pipeline_')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def run_checked(self, cmd, timeout):
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout, text=True)
        self.assertEqual(proc.returncode, 0, '%s failed:\n%s' % (' '.join(cmd), proc.stdout[-3000:]))
        return proc.stdout

    def test_octree_from_playback_matches_ground_truth(self):
        rospkg.RosPack().get_path('scenario_sim')  # a clear error if the simulator is missing
        bag = os.path.join(self.tmp, 'rack.bag')
        tree = os.path.join(self.tmp, 'rack.bt')
        self.run_checked(['rosrun', 'scenario_sim', 'make_scenario',
                          os.path.join(WS, 'config', 'scenes', 'one_rack.yaml'), '--trajectory', 'arm',
                          '--frames', '20', '--duration', '6', '--out', bag], 120)
        self.run_checked(['roslaunch', os.path.join(WS, 'launch', 'build_octree.launch'), 'bag:=' + bag,
                          'save_path:=' + tree, 'save_on_exit:=true', 'exit_at_end:=true', 'resolution:=0.02'], 150)
        self.assertTrue(os.path.exists(tree), 'the builder did not save on exit')
        out = self.run_checked([executable('scd_core', 'octree_truth_iou'), tree,
                                bag[:-4] + '_truth.yaml'], 60)
        values = dict(re.findall(r'(\w+) ([0-9.]+)', out))
        sys.stderr.write('pipeline: %s\n' % out.strip().splitlines()[-1])
        self.assertGreaterEqual(float(values['iou']), IOU_MIN, out)
        self.assertGreaterEqual(float(values['outside_free']), OUTSIDE_FREE_MIN, out)


if __name__ == '__main__':
    rostest.rosrun('spatial_change_detection', 'builder_pipeline', BuilderPipelineTest)
