#pragma once
// One function per bound area of the library, each adding its names to the
// `fvp` module (module.cpp calls them in order).

#include <pybind11/pybind11.h>

namespace fvp::python {

void bindErrors(pybind11::module_& m);   // fvp.Error
void bindCapture(pybind11::module_& m);  // StereoCamera, CaptureFolder
void bindSizing(pybind11::module_& m);   // size_folder, register, associate, fit_ellipse, evaluate
void bindSim(pybind11::module_& m);      // fvp.sim: Scene, Renderer, render
void bindSession(pybind11::module_& m);  // run_session

}  // namespace fvp::python
