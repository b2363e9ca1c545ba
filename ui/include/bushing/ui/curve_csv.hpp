#pragma once
// Plotted curves in the project's curve CSV layout (core::curvesToCsv, the layout of
// `bushing-cli export --format csv`): curve,x_label,y_label,x,y with one row per point.
// The curve name is "<plot title>: <legend name>" (plus " (last valid model)" for a stale
// series); the labels are the plot's axis labels with units (the right axis label for
// right-axis series). The model curves are core::evaluationCurves' (the same points and
// labels, other names). curvesToCsv would quote a comma; names and labels here become one
// plain field anyway (commas and line breaks to ';' and ' ') for tools that split on ','.
#include <QString>
#include <vector>

#include "bushing/core/evaluation/curves.hpp"
#include "bushing/ui/plot_view.hpp"

namespace bushing::ui {

std::vector<core::Curve> plottedCurves(const PlotAxes& axes, const PlotContent& content);

// Writes core::curvesToCsv(curves) through QSaveFile (an existing file survives a failure).
bool writeCurvesCsv(const QString& path, const std::vector<core::Curve>& curves, QString* error);

}  // namespace bushing::ui
