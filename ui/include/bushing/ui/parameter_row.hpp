#pragma once
// One input of the panel: status icon, label, slider over the typical range and a spin
// box with the unit, laid into a row of the caller's grid. The row only displays: edits
// go out as signals, values and issue flags come in from the panel.
#include <QObject>
#include <optional>
#include <string>

#include "bushing/core/design/direction_design.hpp"
#include "bushing/core/support/issue.hpp"
#include "bushing/ui/input_catalog.hpp"

class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QSlider;
class QWidget;

namespace bushing::ui {

// Desktop habits of the designer's editors (sliders, spin boxes, combo boxes, line edits):
// - the mouse wheel changes a value only when the editor has the keyboard focus; over an
//   unfocused editor the event goes on to the scroll area, so scrolling the panel never
//   edits the design;
// - Undo and Redo (Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y) reach the window's undo stack wherever
//   the focus is: a spin box's or line edit's own text undo does not take them.
// Installs the filter and sets Qt::StrongFocus (the wheel gives no focus).
void guardEditor(QWidget* editor);

class ParameterRow : public QObject {
    Q_OBJECT
  public:
    // Adds the row's widgets to `grid` at `row` (columns 0-4), parented to `parent`.
    ParameterRow(const InputSpec& spec, QGridLayout* grid, int row, QWidget* parent);

    const InputSpec& spec() const { return spec_; }
    // The slider spans a range around the input's value (issue 25): one pixel of a drag moves
    // it by at most kMaxStepPerPixel of itself (log scale for inputs that are positive), Shift
    // held kFineDivisor times finer; arrow keys kKeyStep, PgUp/PgDn kPageStep. It re-centres on
    // the value whenever no drag is running (the drag ended, a value came in). Typed values
    // are not limited by it.
    static constexpr double kMaxStepPerPixel = 0.005;
    static constexpr double kKeyStep = 0.005;
    static constexpr double kPageStep = 0.05;
    static constexpr int kFineDivisor = 10;
    QSlider* slider() const { return slider_; }
    const SliderScale& sliderScale() const { return scale_; }
    QDoubleSpinBox* spinBox() const { return spin_; }

    // Shows a value without emitting edited().
    void setValue(double value);
    // Greys the row out when the direction does not read the input; `whyNot` (a
    // sentence: "Not used by the kmax routine.") goes into the tooltip.
    void setUsed(bool used, const QString& whyNot);
    // Shows or hides the row's widgets (an elastic input another curve kind reads).
    void setShown(bool shown);
    bool isShown() const { return shown_; }
    // The unit after the value (rotational directions: deg, N*mm).
    void setUnit(const QString& unit);
    QString unit() const { return unit_; }
    bool isUsed() const { return used_; }
    // Marks the row with the most severe issue naming the input (nullopt: none).
    void setIssue(std::optional<core::Severity> severity, const QString& message);
    std::optional<core::Severity> issue() const { return issue_; }
    // Where the value came from (core::InputOrigin): a tag after the spin box ("assumed",
    // tinted, "fitted", "from data"; none when entered) and `note` in the tooltip.
    void setOrigin(core::InputOrigin origin, const QString& note);
    core::InputOrigin origin() const { return origin_; }
    QLabel* originTag() const { return originTag_; }
    void focusEditor();

  signals:
    void edited(const std::string& key, double value);
    void editFinished();

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void recentre(double value);
    int sliderSpanPx() const;
    void updateToolTips();
    void updateTint();

    InputSpec spec_;
    SliderScale scale_;
    double value_ = 0.0;         // the value shown
    double lastMouseX_ = 0.0;    // the drag: the pointer's x as the slider last saw it ...
    double draggedX_ = 0.0;      // ... and where the slider is told it is (Shift: finer)
    bool synthesizing_ = false;  // a move sent by eventFilter itself
    QLabel* status_;
    QLabel* label_;
    QSlider* slider_;
    QDoubleSpinBox* spin_;
    QLabel* originTag_;
    bool used_ = true;
    bool shown_ = true;
    core::InputOrigin origin_ = core::InputOrigin::Entered;
    QString originNote_;
    QString unusedBy_;
    QString unit_;
    std::optional<core::Severity> issue_;
    QString issueMessage_;
};

}  // namespace bushing::ui
