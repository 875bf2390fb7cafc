# The report's Python package, lamarck_report: catkin_python_setup() installs it into the
# Python path of the devel and install spaces. Not for direct use with pip or setup.py.
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["lamarck_report"], package_dir={"": "src"}))
