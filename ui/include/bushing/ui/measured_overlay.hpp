#pragma once
// Measured data as plot series: the measured loops as small points (drawn beneath the
// model) with the model's loop at each test's own excitation, and the measured |K*| and
// loss angle as markers on the frequency and amplitude plots. One legend entry per file.
#include <vector>

#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/ui/measured_data.hpp"
#include "bushing/ui/plot_view.hpp"

namespace bushing::ui {

struct MeasuredOverlay {
    std::vector<Series> loops;      // loop plot, beneath the model
    std::vector<Series> stiffness;  // |K*| against frequency
    std::vector<Series> lossAngle;  // loss angle against frequency
    std::vector<Series> amplitude;  // |K*| (left) and loss angle (right) against amplitude
};

// Marker shape of the file with Design::measured index `index`.
MarkerShape measuredMarker(int index);

// `model`: the evaluation's model at the measured tests (core::Evaluation::measured); a
// file's model loops are drawn when it holds that file's data (the same MeasuredData),
// else its points only. Nothing is computed here: the evaluation ran the model off the GUI
// thread. `amplitudesMm`: the plotted amplitudes; a measured point within 3 % of one takes its
// colour (as the model curve it is compared with), others are dark grey. On the amplitude
// plot only points within 10 % of one of `amplitudePlotHz` (the frequencies of its sweeps:
// f_qs, f_cal and the tests' own, core::Evaluation::amplitudeSweeps) are shown, each file in
// the legend. A table point without an amplitude is put at `c.amplitudeMm`.
MeasuredOverlay measuredOverlay(const std::vector<MeasuredFile>& files,
                                const std::vector<core::MeasuredModel>& model,
                                const std::vector<double>& amplitudesMm,
                                const core::CalibrationInputs& c,
                                const std::vector<double>& amplitudePlotHz);

}  // namespace bushing::ui
