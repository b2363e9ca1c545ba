#pragma once
// The measured-data files of the design (Design::measured), read and kept in memory.
// The references live in the design (saved by path, every change an undo step through
// DesignPresenter::setDesign); this controller re-reads a file when its reference
// appears, when the design is opened, on reload(), and when a file changes on disk (a
// rig export overwritten, a file deleted: watched, re-read 300 ms after the last change).
// A file that cannot be read is listed with the importer's message, never fatal.
#include <QObject>
#include <QString>

class QFileSystemWatcher;
class QTimer;
#include <memory>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/measured/measured.hpp"

namespace bushing::ui {

class DesignPresenter;

struct MeasuredFile {
    core::Design::MeasuredReference reference;       // as in the design
    QString resolvedPath;                            // the file read (absolute)
    std::shared_ptr<const core::MeasuredData> data;  // null when the file failed
    QString error;                                   // why it failed (file, line, column)
    int index = 0;                                   // position in Design::measured (style key)

    bool ok() const { return data != nullptr; }
    QString fileName() const;  // the file name without folders
    // "6 sine tests", "65 stiffness points", ...
    QString summary() const;
};

// The label of one loop test in lists and tables: the test id, or the file name.
QString measuredTestLabel(const core::MeasuredLoop& loop);

class MeasuredController : public QObject {
    Q_OBJECT
  public:
    explicit MeasuredController(DesignPresenter* presenter, QObject* parent = nullptr);

    DesignPresenter* presenter() const { return presenter_; }
    // Every reference of the design, in file order.
    const std::vector<MeasuredFile>& files() const { return files_; }
    // The files the plots, the deviation table and the fit use: visible, read, and of
    // the direction being edited.
    std::vector<MeasuredFile> activeFiles() const;
    std::vector<core::MeasuredData> activeData() const;

    // Adds a reference (path relative to the design's folder when it has one) as one undo
    // step. `data` is the import already made with `mapping` and `units` (it is not read
    // again).
    void addFile(const QString& path, const core::ColumnMapping& mapping,
                 const core::ColumnUnits& units = {},
                 std::shared_ptr<const core::MeasuredData> data = nullptr);
    void removeFile(int index);
    void setVisible(int index, bool visible);
    // Re-reads every file from disk (after it was fixed or regenerated).
    void reload();

  signals:
    // The list, a file's data or the active set changed.
    void filesChanged();

  private:
    void sync(bool rereadAll);
    void watchFiles();
    void changeReferences(std::vector<core::Design::MeasuredReference> refs, const QString& text);

    DesignPresenter* presenter_;
    QFileSystemWatcher* watcher_;
    QTimer* changedOnDisk_;  // coalesces the bursts of change signals one save makes
    std::vector<MeasuredFile> files_;
    core::Direction direction_ = core::Direction::X;
    QString designPath_;
};

}  // namespace bushing::ui
