from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["wm_json_bridge"], package_dir={"": "src"}))
