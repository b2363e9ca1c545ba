#include "bushing/ui/measured_data.hpp"

#include <QDir>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QTimer>
#include <QUndoStack>

#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/desktop_habits.hpp"

namespace bushing::ui {

namespace {

bool sameMapping(const core::ColumnMapping& a, const core::ColumnMapping& b) {
    return a.time == b.time && a.displacement == b.displacement && a.force == b.force &&
           a.frequency == b.frequency && a.amplitude == b.amplitude && a.stiffness == b.stiffness &&
           a.lossAngle == b.lossAngle && a.test == b.test;
}

bool sameUnits(const core::ColumnUnits& a, const core::ColumnUnits& b) {
    return a.time == b.time && a.displacement == b.displacement && a.force == b.force &&
           a.frequency == b.frequency && a.amplitude == b.amplitude && a.stiffness == b.stiffness &&
           a.lossAngle == b.lossAngle;
}

QString resolvedPath(const core::Design::MeasuredReference& ref, const QString& designPath) {
    return QDir::cleanPath(QFileInfo(QString::fromStdString(core::resolveMeasuredPath(
                                         designPath.toStdString(), ref.path)))
                               .absoluteFilePath());
}

// Reads one reference; the importer's message on failure.
MeasuredFile readReference(const core::Design::MeasuredReference& ref, const QString& designPath) {
    MeasuredFile f;
    f.reference = ref;
    f.resolvedPath = resolvedPath(ref, designPath);
    try {
        core::ImportOptions o;
        o.mapping = ref.mapping;
        o.units = ref.units;
        f.data = std::make_shared<const core::MeasuredData>(
            core::importMeasuredFile(f.resolvedPath.toStdString(), o));
    } catch (const std::exception& e) {
        f.error = QString::fromStdString(e.what());
    }
    return f;
}

}  // namespace

QString MeasuredFile::fileName() const {
    return QFileInfo(resolvedPath).fileName();
}

QString MeasuredFile::summary() const {
    if (!data) return error;
    if (data->kind == core::MeasuredData::Kind::Table)
        return countText(static_cast<long long>(data->table.size()),
                         QStringLiteral("stiffness point"));
    int sine = 0, triangle = 0;
    for (const core::MeasuredLoop& l : data->loops)
        (l.shape == core::LoopShape::Sine ? sine : triangle) += 1;
    QStringList parts;
    if (sine) parts << QStringLiteral("%1 sine test%2").arg(sine).arg(sine == 1 ? "" : "s");
    if (triangle)
        parts << QStringLiteral("%1 constant-speed test%2")
                     .arg(triangle)
                     .arg(triangle == 1 ? "" : "s");
    if (const std::string merged = core::mergedRowsNote(*data); !merged.empty())
        parts << QString::fromStdString(merged);
    return parts.join(QStringLiteral(", "));
}

QString measuredTestLabel(const core::MeasuredLoop& loop) {
    QString name = QString::fromStdString(loop.name);
    // "path/file.csv [id]" -> "id"; "path/file.csv" -> "file.csv"
    const qsizetype open = name.lastIndexOf(QLatin1Char('['));
    if (open >= 0 && name.endsWith(QLatin1Char(']')))
        return name.mid(open + 1, name.size() - open - 2);
    return QFileInfo(name).fileName();
}

MeasuredController::MeasuredController(DesignPresenter* presenter, QObject* parent)
    : QObject(parent),
      presenter_(presenter),
      watcher_(new QFileSystemWatcher(this)),
      changedOnDisk_(new QTimer(this)) {
    changedOnDisk_->setSingleShot(true);
    changedOnDisk_->setInterval(300);
    connect(watcher_, &QFileSystemWatcher::fileChanged, changedOnDisk_,
            qOverload<>(&QTimer::start));
    connect(changedOnDisk_, &QTimer::timeout, this, [this] { sync(true); });
    connect(presenter_, &DesignPresenter::designChanged, this, [this] { sync(false); });
    connect(presenter_, &DesignPresenter::directionChanged, this, [this] { sync(false); });
    // A design opened (or saved elsewhere): relative paths resolve against the new folder.
    connect(presenter_, &DesignPresenter::documentChanged, this, [this] {
        const bool opened = presenter_->undoStack()->count() == 0;  // new / open clear it
        sync(opened || presenter_->filePath() != designPath_);
    });
    sync(true);
}

void MeasuredController::sync(bool rereadAll) {
    const core::Design& d = presenter_->design();
    const QString path = presenter_->filePath();
    std::vector<MeasuredFile> next;
    bool changed = direction_ != presenter_->direction() || designPath_ != path ||
                   d.measured.size() != files_.size();
    for (std::size_t i = 0; i < d.measured.size(); ++i) {
        const core::Design::MeasuredReference& ref = d.measured[i];
        const MeasuredFile* cached = nullptr;
        if (!rereadAll)
            for (const MeasuredFile& f : files_)
                if (f.resolvedPath == resolvedPath(ref, path) &&
                    sameMapping(f.reference.mapping, ref.mapping) &&
                    sameUnits(f.reference.units, ref.units))
                    cached = &f;
        MeasuredFile f = cached ? *cached : readReference(ref, path);
        changed = changed || !cached || cached->reference.visible != ref.visible ||
                  cached->reference.direction != ref.direction ||
                  cached->index != static_cast<int>(i);
        f.reference = ref;
        f.index = static_cast<int>(i);
        next.push_back(std::move(f));
    }
    direction_ = presenter_->direction();
    designPath_ = path;
    files_ = std::move(next);
    watchFiles();
    if (changed || rereadAll) emit filesChanged();
}

void MeasuredController::watchFiles() {
    // Re-armed after every sync: a file replaced by rename (as most tools save) drops out
    // of the watch, and a file that reappears must be watched again.
    if (!watcher_->files().isEmpty()) watcher_->removePaths(watcher_->files());
    QStringList paths;
    for (const MeasuredFile& f : files_)
        if (QFileInfo::exists(f.resolvedPath) && !paths.contains(f.resolvedPath))
            paths << f.resolvedPath;
    if (!paths.isEmpty()) watcher_->addPaths(paths);
}

std::vector<MeasuredFile> MeasuredController::activeFiles() const {
    std::vector<MeasuredFile> out;
    for (const MeasuredFile& f : files_)
        if (f.ok() && f.reference.visible && f.reference.direction == direction_) out.push_back(f);
    return out;
}

std::vector<core::MeasuredData> MeasuredController::activeData() const {
    std::vector<core::MeasuredData> out;
    for (const MeasuredFile& f : activeFiles()) out.push_back(*f.data);
    return out;
}

void MeasuredController::changeReferences(std::vector<core::Design::MeasuredReference> refs,
                                          const QString& text) {
    core::Design d = presenter_->design();
    d.measured = std::move(refs);
    presenter_->setDesign(std::move(d), text);
}

void MeasuredController::addFile(const QString& path, const core::ColumnMapping& mapping,
                                 const core::ColumnUnits& units,
                                 std::shared_ptr<const core::MeasuredData> data) {
    core::Design::MeasuredReference ref;
    // absolute in memory; DesignPresenter::saveFile writes it relative to the design's folder
    ref.path = QDir::cleanPath(QFileInfo(path).absoluteFilePath()).toStdString();
    ref.mapping = mapping;
    ref.units = units;
    ref.direction = presenter_->direction();
    if (data) {  // seed the cache: sync() finds it and does not read the file again
        MeasuredFile f;
        f.reference = ref;
        f.resolvedPath = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
        f.data = std::move(data);
        f.index = -1;
        files_.push_back(std::move(f));
    }
    std::vector<core::Design::MeasuredReference> refs = presenter_->design().measured;
    refs.push_back(ref);
    changeReferences(std::move(refs), QStringLiteral("Import %1").arg(QFileInfo(path).fileName()));
}

void MeasuredController::removeFile(int index) {
    std::vector<core::Design::MeasuredReference> refs = presenter_->design().measured;
    if (index < 0 || index >= static_cast<int>(refs.size())) return;
    const QString name =
        QFileInfo(QString::fromStdString(refs[static_cast<std::size_t>(index)].path)).fileName();
    refs.erase(refs.begin() + index);
    changeReferences(std::move(refs), QStringLiteral("Remove %1").arg(name));
}

void MeasuredController::setVisible(int index, bool visible) {
    std::vector<core::Design::MeasuredReference> refs = presenter_->design().measured;
    if (index < 0 || index >= static_cast<int>(refs.size())) return;
    auto& ref = refs[static_cast<std::size_t>(index)];
    if (ref.visible == visible) return;
    ref.visible = visible;
    const QString name = QFileInfo(QString::fromStdString(ref.path)).fileName();
    changeReferences(std::move(refs),
                     (visible ? QStringLiteral("Show %1") : QStringLiteral("Hide %1")).arg(name));
}

void MeasuredController::reload() {
    sync(true);
}

}  // namespace bushing::ui
