#!/usr/bin/env python3
"""rostest: RViz (software GL, Xvfb) draws region_tool's boxes: green (free) and red (occupied).

The view is replaced by a top-down one looking at the origin, with the free region at +y and the
occupied one at -y, so the two colours must fall on opposite halves of the render area.
Set SCREENSHOT_OUT=/path.png to keep the screenshot.
"""
import os
import shutil
import subprocess
import tempfile
import time
import unittest

import numpy as np
import rospy
import rostest
import yaml


def top_down_config(path_in, path_out):
    """The tool's config with a fixed top-down view (x right, y up on screen)."""
    with open(path_in) as f:
        cfg = yaml.safe_load(f)
    cfg["Visualization Manager"]["Views"]["Current"] = {
        "Class": "rviz/TopDownOrtho", "Name": "Current View", "Target Frame": "<Fixed Frame>",
        "Value": "TopDownOrtho (rviz)", "Angle": 0.0, "Scale": 80.0, "X": 0.0, "Y": 0.0,
        "Near Clip Distance": 0.01, "Invert Z Axis": False}
    cfg["Window Geometry"].update({"Hide Left Dock": True, "Hide Right Dock": True, "Width": 800, "Height": 600})
    with open(path_out, "w") as f:
        yaml.safe_dump(cfg, f)


def start_xvfb():
    """Xvfb on a free display (it writes the number to the pipe); returns (process, ':N')."""
    read_fd, write_fd = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "800x600x24", "-nolisten", "tcp"],
                            pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    with os.fdopen(read_fd) as pipe:
        number = pipe.readline().strip()
    if not number:
        proc.kill()
        raise AssertionError("Xvfb did not start")
    return proc, ":" + number


def colour_masks(png):
    """Boolean masks of clearly green and clearly red pixels of a PNG (read via ImageMagick)."""
    raw = subprocess.run(["convert", png, "-depth", "8", "rgb:-"], capture_output=True, check=True).stdout
    height = int(subprocess.run(["identify", "-format", "%h", png], capture_output=True, text=True).stdout)
    img = np.frombuffer(raw, dtype=np.uint8).reshape(height, -1, 3).astype(int)
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return (g > r + 50) & (g > b + 50), (r > g + 50) & (r > b + 50)


class RvizScreenshotTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="rviz_screenshot_")
        self.xvfb, self.display = start_xvfb()
        self.rviz = None

    def tearDown(self):
        for proc in (self.rviz, self.xvfb):
            if proc is not None:
                proc.terminate()
                try:
                    proc.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    proc.kill()

    def _screenshot(self, env):
        png = os.path.join(self.tmp, "shot.png")
        subprocess.run(["import", "-window", "root", png], env=env, check=True, timeout=30,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return png

    def test_free_region_green_and_occupied_region_red(self):
        config = os.path.join(self.tmp, "top_down.rviz")
        top_down_config(rospy.get_param("~rviz_config"), config)
        env = dict(os.environ, DISPLAY=self.display, LIBGL_ALWAYS_SOFTWARE="1")
        self.rviz = subprocess.Popen(["rviz", "-d", config, "__name:=rviz_under_test"], env=env,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline, png, green, red = time.time() + 150, None, None, None
        while time.time() < deadline:  # wait for RViz to come up and draw; not a speed check
            time.sleep(3)
            self.assertIsNone(self.rviz.poll(), "rviz exited")
            png = self._screenshot(env)
            green, red = colour_masks(png)
            if green.sum() > 2000 and red.sum() > 2000:
                break
        if os.environ.get("SCREENSHOT_OUT"):
            shutil.copy(png, os.environ["SCREENSHOT_OUT"])
        self.assertGreater(green.sum(), 2000, "no green (free) region drawn")
        self.assertGreater(red.sum(), 2000, "no red (occupied) region drawn")
        rows = np.arange(green.shape[0])[:, None]
        green_row = (rows * green).sum() / green.sum()
        red_row = (rows * red).sum() / red.sum()
        # +y (free) is up on screen, -y (occupied) down: green above red, by about 2.4 m * 80 px/m.
        self.assertLess(green_row + 100, red_row)
        middle = green.shape[0] / 2.0
        self.assertLess(green_row, middle)
        self.assertGreater(red_row, middle - 60)


if __name__ == "__main__":
    rospy.init_node("rviz_screenshot_rostest")
    rostest.rosrun("region_definition_tool", "rviz_screenshot", RvizScreenshotTest)
