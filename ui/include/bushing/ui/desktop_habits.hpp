#pragma once
// Small rules every window of the designer follows (issue 25): counts with the right
// plural, save dialogs that propose a file named after the design, and windows that open no
// larger than the screen or the main window.
#include <QDoubleSpinBox>
#include <QSize>
#include <QString>
#include <string>

class QWidget;

namespace bushing::ui {

// "1 cycle", "3 cycles", "0 cycles"; `plural` empty: the singular with an "s".
QString countText(long long n, const QString& singular, const QString& plural = {});

// A file name stem from a design's name: lower case, every run of characters other than
// ASCII letters and digits one "_", none at the ends, at most 60 characters; "bushing" when
// nothing is left ("Front lower control-arm (LH)" -> "front_lower_control_arm_lh").
QString fileStemFromName(const std::string& designName);

// Where a save dialog starts: `stem` + `suffix` ("front_lower_control_arm" + ".adm") in the
// folder of `designPath` (the design's file; empty: never saved, the working folder).
QString suggestedSavePath(const QString& designPath, const QString& stem, const QString& suffix);

// The size a window opens at: `wanted`, no larger than the available area of the screen it
// is on (or the primary one) and, when `mainWindow` is given, than that window.
QSize fittedWindowSize(QSize wanted, const QWidget* window, const QWidget* mainWindow);
// Resizes `window` to fittedWindowSize(wanted, window, its parent's top-level window).
void resizeToFit(QWidget* window, QSize wanted);

// A spin box that shows its value with `significant` digits and no trailing zeros
// ("0.012", "15", "3.475") while it keeps `decimals` places: for frequencies and amplitudes
// that span decades (a 0.012 Hz rig test beside a 15 Hz calibration point).
class SignificantSpinBox : public QDoubleSpinBox {
  public:
    explicit SignificantSpinBox(int significant = 4, int decimals = 6, QWidget* parent = nullptr);
    QString textFromValue(double value) const override;

  private:
    int significant_;
};

}  // namespace bushing::ui
