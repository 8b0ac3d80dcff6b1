"""The wheel's contents, built by CMake: `cmake --install` of a release
build into a staging prefix, whose package folder becomes the wheel's
package and whose bin/dustsim its data file bin/dustsim (installed to
<prefix>/bin beside <prefix>/lib/python3.X/dist-packages, the layout the
package's _paths.py expects, as after `cmake --install`).

DUSTSIM_CMAKE_BUILD_DIR names a configured CMake build folder to use (built
again first, so a no-op when it is up to date); without it the wheel is
built in build/wheel."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Distribution
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parents[2]
STAGING = ROOT / "build" / "wheel-staging"


def project_version() -> str:
    """The version of CMakeLists.txt's project(), the one source of it."""
    for line in (ROOT / "CMakeLists.txt").read_text().splitlines():
        if line.startswith("project(dustsim VERSION "):
            return line.split()[2]
    raise RuntimeError("CMakeLists.txt: no `project(dustsim VERSION X.Y.Z ...)` line")


def cached(build: Path, name: str) -> str:
    """A variable of the build folder's CMake cache."""
    for line in (build / "CMakeCache.txt").read_text().splitlines():
        if line.startswith(name + ":"):
            return line.split("=", 1)[1]
    raise RuntimeError(f"{build}/CMakeCache.txt: no {name} (the Python module is not built there)")


def cmake_stage() -> Path:
    """Builds and installs into STAGING; returns the package's folder there
    (the build's DUSTSIM_PYTHON_INSTALL_DIR, python/CMakeLists.txt)."""
    build = Path(os.environ.get("DUSTSIM_CMAKE_BUILD_DIR") or ROOT / "build" / "wheel")
    if not (build / "CMakeCache.txt").exists():
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        f"-DPython_EXECUTABLE={sys.executable}"], check=True)
    subprocess.run(["cmake", "--build", str(build), "--target", "dustsim", "_dustsim"], check=True)
    shutil.rmtree(STAGING, ignore_errors=True)
    subprocess.run(["cmake", "--install", str(build), "--prefix", str(STAGING)], check=True, stdout=subprocess.DEVNULL)
    package = STAGING / cached(build, "DUSTSIM_PYTHON_INSTALL_DIR") / "dustsim"
    if not (package / "__init__.py").exists():
        raise RuntimeError(f"cmake --install put no package at {package}")
    return package


class BuildWithCMake(build_py):
    """build_py that takes the package from CMake's staging install."""

    def run(self):
        package = cmake_stage()
        target = Path(self.build_lib) / "dustsim"
        shutil.rmtree(target, ignore_errors=True)
        # The staged package; its dist-info is the wheel's own to write.
        shutil.copytree(package, target)


class CompiledDistribution(Distribution):
    """The package holds a compiled module: a platform wheel."""

    def has_ext_modules(self):
        return True


def setup_arguments() -> dict:
    (ROOT / "build").mkdir(exist_ok=True)  # egg_info writes there before anything is built
    return {
        "version": project_version(),
        "packages": ["dustsim"],
        "package_dir": {"": "python"},
        "cmdclass": {"build_py": BuildWithCMake},
        "distclass": CompiledDistribution,
        "data_files": [("bin", [str((STAGING / "bin" / "dustsim").relative_to(ROOT))])],
        "zip_safe": False,
        # egg-info beside the other build output, not in the source tree.
        "options": {"egg_info": {"egg_base": str((ROOT / "build").relative_to(ROOT))}},
    }
