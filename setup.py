"""Builds the extension steady._steady with CMake (see pyproject.toml).

Environment: STEADY_BUILD_SIM=OFF leaves out the MuJoCo layer (steady.sim); CMAKE_ARGS adds
CMake arguments (e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache); STEADY_PYTHON_BUILD_DIR keeps
the CMake build folder between installs; STEADY_JOBS sets the parallel build (default 2).
"""

import os
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        out = os.path.dirname(os.path.abspath(self.get_ext_fullpath(ext.name)))
        build = os.path.abspath(os.environ.get("STEADY_PYTHON_BUILD_DIR")
                                or os.path.join(self.build_temp, "cmake"))
        sim = os.environ.get("STEADY_BUILD_SIM", "ON")
        configure = [
            "cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
            "-DSTEADY_BUILD_PYTHON=ON", "-DSTEADY_BUILD_TESTS=OFF", "-DSTEADY_BUILD_BENCH=OFF",
            "-DSTEADY_BUILD_EXAMPLES=OFF", "-DSTEADY_BUILD_SIM=" + sim,
            "-DPython3_EXECUTABLE=" + sys.executable, "-DSTEADY_PYTHON_OUTPUT_DIR=" + out,
        ] + shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.run(configure, check=True)
        jobs = os.environ.get("STEADY_JOBS", "2")
        subprocess.run(["cmake", "--build", build, "-j" + jobs, "--target", "steady_python"],
                       check=True)
        if sim != "OFF":
            os.makedirs(os.path.join(out), exist_ok=True)
            shutil.copy(os.path.join(ROOT, "apps", "steady-sim", "plot_sim.py"),
                        os.path.join(out, "plot_sim.py"))


setup(ext_modules=[CMakeExtension("steady._steady")], cmdclass={"build_ext": CMakeBuild})
