#pragma once
// The designer's plotted curves as plain data (also exported as CSV by the CLI).
#include <string>
#include <vector>

#include "bushing/core/calibration.hpp"

namespace bushing::core {

struct Curve {
    std::string name;    // e.g. "loop x0=0.5mm f=15Hz"
    std::string xLabel;  // with unit, e.g. "displacement [mm]"
    std::string yLabel;
    std::vector<double> x, y;
};

struct CurveOptions {
    std::vector<double> amplitudesMm{0.2, 0.5, 1.0, 1.5};
    double loopFrequencyHz = 0.0;  // 0: f_cal
    double fMinHz = 0.1, fMaxHz = 100.0;
    int sweepPoints = 200;
    int loopPoints = 512;
};

// Curves of a calibrated direction: hysteresis loops, dynamic stiffness and loss angle vs
// frequency, static curve (elastic and elastic + friction backbone), dynamic stiffness
// and loss angle vs amplitude at f_cal. Empty when the design has errors.
std::vector<Curve> designCurves(const DirectionDesign& d, const CurveOptions& o = {});

// Long format: curve,x_label,y_label,x,y (one row per point).
std::string curvesToCsv(const std::vector<Curve>& curves);

}  // namespace bushing::core
