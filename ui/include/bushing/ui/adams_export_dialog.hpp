#pragma once
// Export > Adams FIELD statements (.adm) / Adams/Car bushing file (.bus): the export
// options, a read-only preview of the exact text that will be written (rebuilt by the
// presenter's export job off the GUI thread on every option change, newest options win),
// and Save (QSaveFile). The dialog computes nothing: the texts come from
// DesignPresenter::adamsFieldJob / adamsBusJob.
#include <QDialog>
#include <QFutureWatcher>
#include <QString>

#include "bushing/core/export/adams.hpp"
#include "bushing/ui/design_presenter.hpp"

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QSpinBox;

namespace bushing::ui {

class DesignPresenter;

class AdamsExportDialog : public QDialog {
    Q_OBJECT
  public:
    enum class Format { Field, Bus };

    AdamsExportDialog(DesignPresenter* presenter, Format format, QWidget* parent = nullptr);

    Format format() const { return format_; }
    core::FieldExportOptions fieldOptions() const;
    core::BusExportOptions busOptions() const;
    // The text shown in the preview (what Save writes); empty while the design has errors
    // and while the preview of the current options is being computed.
    QString previewText() const;
    // False while the preview of the current options is being computed.
    bool previewReady() const { return !running_ && !stale_; }
    QString errorText() const { return error_; }
    // Writes the preview text to `path`; false with a message in *error.
    bool saveTo(const QString& path, QString* error) const;
    // The file Save wrote (empty until then).
    QString savedPath() const { return savedPath_; }

    // The option editors (for tests).
    QSpinBox* fieldIdSpin() const { return fieldId_; }
    QSpinBox* iMarkerSpin() const { return iMarker_; }
    QSpinBox* jMarkerSpin() const { return jMarker_; }
    QLineEdit* libraryEdit() const { return library_; }
    QLineEdit* routineEdit() const { return routine_; }
    QComboBox* unitsCombo() const { return units_; }

  private:
    void refresh();  // starts the preview job (or marks the running one stale)
    void showResult();
    void saveDialog();

    DesignPresenter* presenter_;
    Format format_;
    QString timestamp_;  // fixed for the dialog's life, so preview and file agree
    QString error_;
    QString savedPath_;
    QFutureWatcher<DesignPresenter::ExportText> watcher_;
    bool running_ = false;  // a preview job runs
    bool stale_ = false;    // the options changed while it ran: run again when it ends
    QSpinBox* fieldId_ = nullptr;
    QSpinBox* iMarker_ = nullptr;
    QSpinBox* jMarker_ = nullptr;
    QLineEdit* library_ = nullptr;
    QLineEdit* routine_ = nullptr;
    QComboBox* units_ = nullptr;
    QDoubleSpinBox* travel_ = nullptr;
    QSpinBox* points_ = nullptr;
    QPlainTextEdit* preview_;
    QLabel* status_;
    QDialogButtonBox* buttons_;
};

}  // namespace bushing::ui
