// The `fvp` extension module (fvp/_fvp): the bound areas, one file each.
#include "bindings.hpp"

PYBIND11_MODULE(_fvp, m) {
  m.doc() =
      "fvp: apple fruitlet sizing and next-best-view planning (C++ library bindings).\n\n"
      "Capture folders, the sizing pipeline of fvp-size and its stages on NumPy arrays,\n"
      "metrics against ground truth, the simulator (fvp.sim) and planning sessions.";
  m.attr("__version__") = FVP_VERSION;
  fvp::python::bindErrors(m);
  fvp::python::bindCapture(m);
  fvp::python::bindSizing(m);
  fvp::python::bindSim(m);
  fvp::python::bindSession(m);
}
