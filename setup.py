"""setuptools' entry for pyproject.toml: the build itself is CMake's
(python/wheel/setup_cmake.py)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "python" / "wheel"))

from setup_cmake import setup_arguments  # noqa: E402
from setuptools import setup  # noqa: E402

setup(**setup_arguments())
