"""fvp: apple fruitlet sizing and next-best-view planning.

Bindings of the fvp C++ library (the extension module fvp._fvp): capture
folders as NumPy arrays, the fvp-size pipeline and its stages, metrics against
ground truth, the simulator (fvp.sim) and planning sessions. See docs/python.md.
"""

import sys as _sys

from ._fvp import (  # noqa: F401
    CaptureFolder,
    Error,
    StereoCamera,
    __version__,
    associate,
    evaluate,
    fit_ellipse,
    register,
    run_session,
    size_folder,
    sim,
)

# `import fvp.sim` and `from fvp.sim import render` find the extension's submodule.
_sys.modules[__name__ + ".sim"] = sim

__all__ = [
    "CaptureFolder",
    "Error",
    "StereoCamera",
    "associate",
    "evaluate",
    "fit_ellipse",
    "register",
    "run_session",
    "sim",
    "size_folder",
]
