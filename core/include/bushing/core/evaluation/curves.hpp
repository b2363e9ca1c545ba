#pragma once
// The plotted curves of a direction as plain data, for `bushing-cli export --format csv`:
// the curves of evaluate() (evaluation.hpp), the same ones the designer plots and exports.
#include <string>
#include <vector>

#include "bushing/core/evaluation/evaluation.hpp"

namespace bushing::core {

struct Curve {
    std::string name;    // e.g. "loop x0=0.5mm f=15Hz"
    std::string xLabel;  // with unit, e.g. "Displacement x [mm]"
    std::string yLabel;
    std::vector<double> x, y;
};

// The model curves of an evaluation, in this order: the quasi-static reference loop, the
// loops at the options' amplitudes, |K*| and loss angle against frequency per amplitude,
// the static curve (elastic, and for rubber the elastic + friction backbone), |K*| and loss
// angle against amplitude at f_qs and at f_cal. Labels are the designer's axis titles
// (rotational directions in deg and N*mm). Empty when the evaluation has no model.
std::vector<Curve> evaluationCurves(const Evaluation& e);
// evaluationCurves(evaluate(d, o)).
std::vector<Curve> designCurves(const DirectionDesign& d, const PlotOptions& o = {});

// Long format: curve,x_label,y_label,x,y (one row per point).
std::string curvesToCsv(const std::vector<Curve>& curves);

}  // namespace bushing::core
