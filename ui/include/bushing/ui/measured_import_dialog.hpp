#pragma once
// File > Import Measured Data: a preview of the file's first rows, the lines of metadata
// skipped before the header and the header line (found, or picked when no row names the
// roles), the column mapping (detected, editable per role) with the units read from the
// headers, and what the importer detected (tests, amplitude, frequency, cycles, shape) or
// its error message. The detection re-runs on every edit; MeasuredImportModel holds the
// state so tests drive it without the dialog.
#include <QDialog>
#include <QString>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "bushing/core/design/measured_columns.hpp"
#include "bushing/core/measured/measured.hpp"

class QComboBox;
class QLabel;
class QSpinBox;
class QTableWidget;
class QPlainTextEdit;
class QDialogButtonBox;

namespace bushing::ui {

// The column roles (core::ColumnRole, measured_columns.hpp), in dialog order.
using core::ColumnRole;
inline constexpr std::size_t kColumnRoleCount = core::kColumnRoles.size();
// The role's name in the dialog ("Stiffness |K*|").
QString columnRoleLabel(ColumnRole r);
// Units the importer reads for a role, the core unit first (core::columnRoleUnits).
QStringList roleUnits(ColumnRole r);

class MeasuredImportModel {
  public:
    // Reads the file once (the mapping edits re-run the import on the text in memory).
    bool load(const QString& path);
    QString path() const { return path_; }

    void setMapping(const core::ColumnMapping& m);
    const core::ColumnMapping& mapping() const { return mapping_; }
    // Sets one role's column ("" = automatic) and re-runs the import.
    void setColumn(ColumnRole role, const std::string& header);
    // Sets the unit a role's column is read in ("" = the header's) and re-runs the import.
    void setUnit(ColumnRole role, const std::string& unit);
    const core::ColumnUnits& units() const { return units_; }
    // Sets the header line (1-based; 0 = the first row naming the roles) and re-runs the
    // preview and the import.
    void setHeaderLine(int line);
    int headerLine() const { return headerLine_; }

    const core::CsvPreview& preview() const { return preview_; }
    // The import with the current mapping: data, or null with error().
    std::shared_ptr<const core::MeasuredData> data() const { return data_; }
    bool ok() const { return data_ != nullptr; }
    QString error() const { return error_; }
    // The column the import used for `role` (header as in the file), or "".
    std::string detectedColumn(ColumnRole role) const;
    // The detected column's unit and conversion, "force [kN] -> x 1000 N" style text, to the
    // units of the file's kind of test (a torque in N*m: "x 1000 N*mm"), or of `direction`'s
    // kind when the file does not say.
    QString detectedUnit(ColumnRole role, core::Direction direction = core::Direction::X) const;
    // One line per test: shape, f, x0, cycles used / run-in skipped; or the table size. The
    // amplitude in the units of the file's kind of test, or of `direction` when its columns
    // do not say; a file of the other kind than `direction` says it will not be compared.
    QString detectionText(core::Direction direction = core::Direction::X) const;

  private:
    void run();

    QString path_;
    std::string text_;
    core::ColumnMapping mapping_;
    core::ColumnUnits units_;
    int headerLine_ = 0;
    core::CsvPreview preview_;
    std::shared_ptr<const core::MeasuredData> data_;
    QString error_;
};

class MeasuredImportDialog : public QDialog {
    Q_OBJECT
  public:
    // `direction`: the one the data is for (units of a file that does not state its own,
    // and whether it will be compared).
    explicit MeasuredImportDialog(QWidget* parent = nullptr,
                                  core::Direction direction = core::Direction::X);
    // Loads the file into the model and the widgets; false (and the message shown) when
    // the file cannot be read at all.
    bool load(const QString& path);
    // The direction the data is for (the units of a file that does not state its own, and
    // whether Import is offered).
    void setDirection(core::Direction direction);
    core::Direction direction() const { return direction_; }
    MeasuredImportModel& model() { return model_; }
    QComboBox* roleCombo(ColumnRole r) const { return combos_[static_cast<std::size_t>(r)]; }
    QComboBox* unitCombo(ColumnRole r) const { return unitCombos_[static_cast<std::size_t>(r)]; }
    // The header line (0: "automatic") and the text of the lines skipped before it.
    QSpinBox* headerLineBox() const { return headerLine_; }
    QPlainTextEdit* preambleView() const { return preamble_; }

  private:
    void fillPreview();
    void fillCombos();
    void refresh();

    MeasuredImportModel model_;
    core::Direction direction_;
    QTableWidget* preview_;
    QSpinBox* headerLine_;
    QLabel* headerNote_;
    QPlainTextEdit* preamble_;
    // the preview's header (line, cells) the widgets were filled for
    int shownHeaderLine_ = -1;
    std::vector<std::string> shownHeader_;
    std::array<QComboBox*, kColumnRoleCount> combos_{};
    std::array<QComboBox*, kColumnRoleCount> unitCombos_{};
    std::array<QLabel*, kColumnRoleCount> units_{};
    QPlainTextEdit* detection_;
    QDialogButtonBox* buttons_;
    bool filling_ = false;
};

}  // namespace bushing::ui
