#include "bushing/ui/design_presenter.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QSaveFile>
#include <algorithm>
#include <cmath>

#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/measured/static_curve_import.hpp"
#include "bushing/core/support/errors.hpp"
#include "bushing/core/support/units.hpp"
#include "bushing/ui/evaluation_runner.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "edit_commands.hpp"

namespace bushing::ui {

namespace {

bool shown(const core::Design& d, core::Direction direction) {
    return d.directions.count(direction) > 0 || d.sameAs.count(direction) > 0;
}

// Fills the inputs of the type a direction switches to from the stiffness it has now,
// unless they were set before (differ from the struct defaults).
void seedType(core::DirectionDesign& d, core::BushingType to) {
    const auto stiffness = [&] {
        switch (d.type) {
            case core::BushingType::Rubber:  // in-phase stiffness: dynamic for a linear
                                             // bushing, quasi-static for a main spring
                return to == core::BushingType::Hydro
                           ? d.calibration.kQsNPerMm *
                                 std::cos(core::degToRad(d.calibration.phaseQsDeg))
                           : d.calibration.kDynNPerMm *
                                 std::cos(core::degToRad(d.calibration.phaseDynDeg));
            case core::BushingType::Linear:
                return d.linear.kNPerMm;
            case core::BushingType::Hydro:
                return d.hydro.kStaticNPerMm;
        }
        return 1000.0;
    }();
    const bool usable = std::isfinite(stiffness) && stiffness > 0.0;
    if (to == core::BushingType::Linear && usable) {
        const core::LinearInputs fresh;
        const core::LinearInputs& l = d.linear;
        if (l.kNPerMm == fresh.kNPerMm && l.cNsPerMm == fresh.cNsPerMm &&
            l.byLossAngle == fresh.byLossAngle) {
            d.linear.kNPerMm = stiffness;
            d.linear.byLossAngle = true;
            if (d.type == core::BushingType::Rubber) {
                d.linear.lossAngleDeg = d.calibration.phaseDynDeg;
                d.linear.frequencyHz = d.calibration.frequencyHz;
            }
        }
    }
    if (to == core::BushingType::Hydro && usable) {
        const core::HydroInputs fresh;
        const core::HydroInputs& h = d.hydro;
        if (h.kStaticNPerMm == fresh.kStaticNPerMm && h.kHighNPerMm == fresh.kHighNPerMm) {
            d.hydro.kStaticNPerMm = stiffness;
            d.hydro.kHighNPerMm = stiffness * fresh.kHighNPerMm / fresh.kStaticNPerMm;
        }
    }
}

}  // namespace

core::Direction editedDirection(const core::Design& d) {
    for (core::Direction direction : core::kAllDirections)  // file order: x first
        if (shown(d, direction)) return direction;
    return core::Direction::X;
}

DesignPresenter::DesignPresenter(QObject* parent)
    : QObject(parent), runner_(new EvaluationRunner(this)) {
    watcher_ = new QFileSystemWatcher(this);
    connect(watcher_, &QFileSystemWatcher::fileChanged, this, [this] { checkFileOnDisk(); });
    connect(runner_, &EvaluationRunner::evaluated, this, &DesignPresenter::onEvaluated);
    connect(&undo_, &QUndoStack::cleanChanged, this, &DesignPresenter::documentChanged);
    replaceDesign(core::defaultDesign(), QString());
}

DesignPresenter::~DesignPresenter() = default;

core::DirectionDesign DesignPresenter::defaultDirection(core::Direction direction) {
    static const std::vector<std::pair<core::Direction, core::DirectionDesign>> defaults =
        core::modelledDirections(core::defaultDesign());
    for (const auto& [dir, d] : defaults)
        if (dir == direction) return d;
    for (const auto& [dir, d] : defaults)  // a default of the same kind
        if (core::isRotational(dir) == core::isRotational(direction)) return d;
    return {};
}

DirectionState DesignPresenter::directionState(core::Direction direction) const {
    if (design_.directions.count(direction)) return DirectionState::Modelled;
    const auto it = design_.sameAs.find(direction);
    if (it != design_.sameAs.end() && design_.directions.count(it->second))
        return DirectionState::SameAs;
    return DirectionState::NotModelled;
}

std::optional<core::Direction> DesignPresenter::sameAsTarget(core::Direction direction) const {
    if (directionState(direction) != DirectionState::SameAs) return std::nullopt;
    return design_.sameAs.at(direction);
}

std::vector<core::Direction> DesignPresenter::sameAsCandidates(core::Direction direction) const {
    std::vector<core::Direction> out;
    for (const auto& [dir, d] : design_.directions)  // file order
        if (dir != direction && core::isRotational(dir) == core::isRotational(direction))
            out.push_back(dir);
    return out;
}

const core::DirectionDesign& DesignPresenter::rubber() const {
    switch (directionState(direction_)) {
        case DirectionState::Modelled:
            return design_.directions.at(direction_);
        case DirectionState::SameAs:
            return design_.directions.at(design_.sameAs.at(direction_));
        case DirectionState::NotModelled:
            break;
    }
    return shownDefault_;
}

core::DirectionDesign* DesignPresenter::editableRubber() {
    const auto it = design_.directions.find(direction_);
    return it == design_.directions.end() ? nullptr : &it->second;
}

double DesignPresenter::value(const std::string& key) const {
    return inputValue(rubber(), key);
}

bool DesignPresenter::evaluationPending() const {
    return !latest_ || latest_->sequence != requested_;
}

void DesignPresenter::newDesign() {
    replaceDesign(core::defaultDesign(), QString());
}

bool DesignPresenter::openFile(const QString& path, QString* error) {
    const auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    const QFileInfo info(path);
    const QString shownPath = QDir::toNativeSeparators(path);
    // Checked before reading, so a folder, a device or a huge file never reaches the
    // parser and the current design stays.
    if (!info.exists()) return fail(QStringLiteral("Cannot open %1: no such file.").arg(shownPath));
    if (info.isDir())
        return fail(
            QStringLiteral("Cannot open %1: it is a folder, not a design file.").arg(shownPath));
    if (!info.isFile())
        return fail(QStringLiteral("Cannot open %1: not a regular file.").arg(shownPath));
    if (info.size() == 0)
        return fail(
            QStringLiteral("Cannot open %1: the file is empty (0 bytes), not a design file.")
                .arg(shownPath));
    if (info.size() > kMaxDesignBytes)
        return fail(QStringLiteral("Cannot open %1: it is %2 MB, far larger than a design file "
                                   "(at most %3 MB); it was not read.")
                        .arg(shownPath)
                        .arg(static_cast<double>(info.size()) / (1024.0 * 1024.0), 0, 'f', 0)
                        .arg(kMaxDesignBytes / (1024 * 1024)));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("Cannot open %1: %2%3")
                        .arg(shownPath, file.errorString(),
                             info.isReadable() ? QString()
                                               : QStringLiteral(" (no permission to read it)")));
    const QByteArray bytes = file.read(kMaxDesignBytes + 1);
    if (bytes.size() > kMaxDesignBytes)
        return fail(QStringLiteral("Cannot open %1: it grew beyond %2 MB while being read.")
                        .arg(shownPath)
                        .arg(kMaxDesignBytes / (1024 * 1024)));
    try {
        // Measured-data references are absolute in memory (relative ones resolved against
        // this file's folder) and written relative to wherever the design is saved, so a
        // Save As into another folder, and undo across it, keep pointing at the same files.
        core::Design d = core::rebaseMeasuredReferences(
            core::parseDesign(bytes.toStdString(), path.toStdString()),
            info.absoluteFilePath().toStdString(), std::string());
        replaceDesign(std::move(d), info.absoluteFilePath());
        watch(filePath_, bytes);
        return true;
    } catch (const core::InputError& e) {
        return fail(QString::fromStdString(e.what()));
    } catch (const std::exception& e) {
        return fail(QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())));
    }
}

bool DesignPresenter::saveFile(const QString& path, QString* error) {
    const QString shownPath = QDir::toNativeSeparators(path);
    const QString folder = QDir::toNativeSeparators(QFileInfo(path).absolutePath());
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral(
                         "Cannot save %1: %2.\nCheck that the folder %3 exists and is "
                         "writable; any previous file there is unchanged.")
                         .arg(shownPath, file.errorString(), folder);
        return false;
    }
    const std::string json = core::designToJson(core::rebaseMeasuredReferences(
        design_, std::string(), QFileInfo(path).absoluteFilePath().toStdString()));
    const auto size = static_cast<qint64>(json.size());
    if (file.write(json.data(), size) != size || !file.commit()) {
        if (error)
            *error = QStringLiteral("Cannot save %1: %2.\nThe previous file is unchanged.")
                         .arg(shownPath, file.errorString());
        file.cancelWriting();
        return false;
    }
    filePath_ = QFileInfo(path).absoluteFilePath();
    watch(filePath_, QByteArray(json.data(), static_cast<qsizetype>(json.size())));
    undo_.setClean();
    emit documentChanged();
    return true;
}

void DesignPresenter::watch(const QString& path, const QByteArray& contents) {
    diskContents_ = contents;
    const QStringList files = watcher_->files();
    for (const QString& f : files)
        if (f != path) watcher_->removePath(f);
    if (!path.isEmpty() && !watcher_->files().contains(path)) watcher_->addPath(path);
}

void DesignPresenter::checkFileOnDisk() {
    if (filePath_.isEmpty() || checkingDisk_) return;
    checkingDisk_ = true;
    const QString path = filePath_;
    const QFileInfo info(path);
    if (!info.exists()) {
        emit fileReloadFailed(QStringLiteral("%1 was deleted or moved on disk; the design "
                                             "shown is kept (save it to write it again).")
                                  .arg(QDir::toNativeSeparators(path)));
        checkingDisk_ = false;
        return;
    }
    if (!watcher_->files().contains(path)) watcher_->addPath(path);  // replaced by a rename
    QByteArray bytes;
    QFile file(path);
    if (info.size() <= kMaxDesignBytes && file.open(QIODevice::ReadOnly))
        bytes = file.read(kMaxDesignBytes + 1);
    if (bytes == diskContents_) {  // our own save, or touched without a change
        checkingDisk_ = false;
        return;
    }
    const bool reload = reloadPrompt_ && reloadPrompt_(path, isModified());
    if (reload) {
        QString error;
        if (!openFile(path, &error)) {
            diskContents_ = bytes;  // do not ask again for the same contents
            undo_.resetClean();
            emit fileReloadFailed(error);
        }
    } else {
        diskContents_ = bytes;
        undo_.resetClean();  // the design shown differs from the file: saving writes it
        emit documentChanged();
    }
    checkingDisk_ = false;
}

namespace {

template <typename Export>
QString exportText(Export&& run, QString* error) {
    try {
        return QString::fromStdString(run());
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
    }
    return {};
}

}  // namespace

QString DesignPresenter::adamsFieldText(const core::FieldExportOptions& options,
                                        QString* error) const {
    return exportText([&] { return core::exportFieldStatements(design_, options); }, error);
}

QString DesignPresenter::adamsBusText(const core::BusExportOptions& options, QString* error) const {
    return exportText([&] { return core::exportBusFile(design_, options); }, error);
}

std::function<DesignPresenter::ExportText()> DesignPresenter::adamsFieldJob(
    const core::FieldExportOptions& options) const {
    return [design = design_, options] {
        ExportText r;
        r.text = exportText([&] { return core::exportFieldStatements(design, options); }, &r.error);
        return r;
    };
}

std::function<DesignPresenter::ExportText()> DesignPresenter::adamsBusJob(
    const core::BusExportOptions& options) const {
    return [design = design_, options] {
        ExportText r;
        r.text = exportText([&] { return core::exportBusFile(design, options); }, &r.error);
        return r;
    };
}

bool DesignPresenter::writeTextFile(const QString& path, const QString& text, QString* error) {
    QSaveFile file(path);
    const QByteArray bytes = text.toUtf8();
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error) *error = QStringLiteral("Cannot write %1: %2").arg(path, file.errorString());
        file.cancelWriting();
        return false;
    }
    return true;
}

void DesignPresenter::setValue(const std::string& key, double value) {
    if (!findInput(key) || !editableRubber()) return;
    const double before = this->value(key);
    core::DirectionDesign probe = rubber();
    setInputValue(probe, key, value);
    const double after = inputValue(probe, key);
    if (after == before || (std::isnan(after) && std::isnan(before))) return;
    const core::InputProvenance* origin = rubber().provenanceOf(key);
    undo_.push(new SetInputCommand(this, direction_, key, before, after, editSession_,
                                   origin ? std::optional(*origin) : std::nullopt));
}

void DesignPresenter::finishEdit() {
    ++editSession_;
}

void DesignPresenter::setRoutine(core::Routine routine) {
    if (!editableRubber() || routine == rubber().routine) return;
    ++editSession_;
    undo_.push(new SetRoutineCommand(this, direction_, rubber().routine, routine));
}

void DesignPresenter::setName(const QString& name) {
    const std::string after = name.toStdString();
    if (after == design_.name) return;
    undo_.push(new SetNameCommand(this, design_.name, after, editSession_));
}

void DesignPresenter::setDesign(core::Design design, const QString& undoText) {
    pushDesign(std::move(design), undoText);
}

void DesignPresenter::pushDesign(core::Design after, const QString& text) {
    ++editSession_;
    undo_.push(new SetDesignCommand(this, design_, std::move(after), text, direction_));
    ++editSession_;
}

void DesignPresenter::setCurrentDirection(core::Direction direction) {
    if (direction == direction_) return;
    ++editSession_;
    showDirection(direction);
    changed();
}

void DesignPresenter::showDirection(core::Direction direction) {
    if (direction == direction_) return;
    direction_ = direction;
    shownDefault_ = defaultDirection(direction_);
    latest_.reset();
    lastValid_.reset();  // another direction's curves are not this one's "last valid"
    viewChanged_ = true;
    updateOtherIssues();
    emit directionChanged();
}

void DesignPresenter::updateOtherIssues() {
    othersPending_ = true;  // the next request asks for them
    othersFrom_ = 0;        // and results of earlier requests do not count
}

void DesignPresenter::setDirectionType(core::BushingType type) {
    core::DirectionDesign* d = editableRubber();
    if (!d || d->type == type) return;
    core::Design after = design_;
    core::DirectionDesign& r = after.directions.at(direction_);
    seedType(r, type);
    r.type = type;
    pushDesign(
        std::move(after),
        QStringLiteral("make %1 %2").arg(directionTitle(direction_), bushingTypeTitle(type)));
}

void DesignPresenter::setElasticKind(core::ElasticKind kind) {
    core::DirectionDesign* d = editableRubber();
    if (!d || d->type != core::BushingType::Rubber || d->elastic.kind == kind) return;
    core::Design after = design_;
    core::DirectionDesign& r = after.directions.at(direction_);
    if (kind == core::ElasticKind::Table && r.elastic.table.empty())
        r.elastic.table = core::sampledTable(r.elastic, core::staticCurveRangeMm(r), kTableSamples);
    r.elastic.kind = kind;
    const std::string_view name = core::elasticKindName(kind);
    pushDesign(std::move(after),
               QStringLiteral("make %1 elastic curve %2")
                   .arg(directionTitle(direction_),
                        QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()))));
}

void DesignPresenter::setElasticTable(std::vector<core::ElasticPoint> table,
                                      const QString& undoText, bool makeTable) {
    core::DirectionDesign* d = editableRubber();
    if (!d || d->type != core::BushingType::Rubber) return;
    if (d->elastic.table == table && (!makeTable || d->elastic.kind == core::ElasticKind::Table))
        return;
    core::Design after = design_;
    core::ElasticParameters& e = after.directions.at(direction_).elastic;
    e.table = std::move(table);
    if (makeTable) e.kind = core::ElasticKind::Table;
    pushDesign(std::move(after), undoText);
}

void DesignPresenter::modelDirection() {
    if (directionState() != DirectionState::NotModelled) return;
    core::Design after = design_;
    after.sameAs.erase(direction_);
    after.directions[direction_] = defaultDirection(direction_);
    pushDesign(std::move(after),
               QStringLiteral("model direction %1").arg(directionTitle(direction_)));
}

void DesignPresenter::removeDirection() {
    const DirectionState state = directionState();
    if (state == DirectionState::NotModelled) return;
    core::Design after = design_;
    if (state == DirectionState::Modelled) {
        for (auto it = after.sameAs.begin(); it != after.sameAs.end();) {
            if (it->second == direction_) {  // followers keep the bushing they had
                after.directions[it->first] = design_.directions.at(direction_);
                it = after.sameAs.erase(it);
            } else {
                ++it;
            }
        }
        after.directions.erase(direction_);
    }
    after.sameAs.erase(direction_);
    pushDesign(std::move(after),
               QStringLiteral("remove direction %1").arg(directionTitle(direction_)));
}

void DesignPresenter::setSameAs(core::Direction target) {
    const std::vector<core::Direction> candidates = sameAsCandidates(direction_);
    if (std::find(candidates.begin(), candidates.end(), target) == candidates.end()) return;
    if (sameAsTarget(direction_) == target) return;
    core::Design after = design_;
    after.directions.erase(direction_);
    after.sameAs[direction_] = target;
    for (auto& [follower, followed] : after.sameAs)  // no chains: followers follow the target
        if (followed == direction_) followed = target;
    pushDesign(std::move(after), QStringLiteral("make %1 the same as %2")
                                     .arg(directionTitle(direction_), directionTitle(target)));
}

void DesignPresenter::makeIndependent() {
    if (directionState() != DirectionState::SameAs) return;
    core::Design after = design_;
    after.directions[direction_] = design_.directions.at(*sameAsTarget(direction_));
    after.sameAs.erase(direction_);
    pushDesign(std::move(after),
               QStringLiteral("make %1 independent").arg(directionTitle(direction_)));
}

void DesignPresenter::setLinearByLossAngle(bool byLossAngle) {
    core::DirectionDesign* d = editableRubber();
    if (!d || d->type != core::BushingType::Linear || d->linear.byLossAngle == byLossAngle) return;
    core::Design after = design_;
    core::LinearInputs& l = after.directions.at(direction_).linear;
    const double w = core::hzToRadPerS(l.frequencyHz);
    if (byLossAngle) {
        if (l.kNPerMm > 0.0 && w > 0.0 && std::isfinite(l.cNsPerMm))
            l.lossAngleDeg = core::radToDeg(std::atan(w * l.cNsPerMm / l.kNPerMm));
    } else {
        const double c = l.dampingNsPerMm();
        if (std::isfinite(c) && c >= 0.0) l.cNsPerMm = c;
    }
    l.byLossAngle = byLossAngle;
    pushDesign(
        std::move(after),
        byLossAngle
            ? QStringLiteral("enter %1 damping as loss angle").arg(directionTitle(direction_))
            : QStringLiteral("enter %1 damping as c").arg(directionTitle(direction_)));
}

void DesignPresenter::applyDesign(const core::Design& design, core::Direction direction) {
    design_ = design;
    showDirection(direction);
    updateOtherIssues();
    changed();
}

void DesignPresenter::applyValue(core::Direction direction, const std::string& key, double value,
                                 const std::optional<core::InputProvenance>& origin) {
    showDirection(direction);
    if (core::DirectionDesign* d = editableRubber()) {
        setInputValue(*d, key, value);
        if (origin)
            d->origins[key] = *origin;
        else
            d->origins.erase(key);
    }
    changed();
}

void DesignPresenter::applyRoutine(core::Direction direction, core::Routine routine) {
    showDirection(direction);
    if (core::DirectionDesign* d = editableRubber()) d->routine = routine;
    changed();
}

void DesignPresenter::applyName(const std::string& name) {
    design_.name = name;
    emit designChanged();
}

void DesignPresenter::replaceDesign(core::Design design, const QString& path) {
    design_ = std::move(design);
    const core::Direction first = editedDirection(design_);
    if (first != direction_) {
        direction_ = first;
        emit directionChanged();
    }
    shownDefault_ = defaultDirection(direction_);
    updateOtherIssues();
    filePath_ = path;
    watch(path, {});
    undo_.clear();
    ++editSession_;
    lastValid_.reset();
    latest_.reset();
    viewChanged_ = true;
    changed();
    emit documentChanged();
}

void DesignPresenter::changed() {
    requestEvaluation();
    if (viewChanged_) firstOfDocument_ = requested_;  // results for another view: dropped
    viewChanged_ = false;
    emit designChanged();
}

void DesignPresenter::requestEvaluation() {
    if (!userAmplitudes_ && !measured_.empty()) {  // the design's x0 may have changed
        const std::vector<double> before = plotOptions_.amplitudesMm;
        applyPlotDefaults();
        if (plotOptions_.amplitudesMm != before) emit plotOptionsChanged();
    }
    PlotOptions o = plotOptions_;
    o.direction = direction_;
    o.directionModelled = directionState() != DirectionState::NotModelled;
    o.measured = measured_;
    if (othersPending_) {
        // the directions not shown: validated with the evaluation, off the GUI thread
        std::vector<core::OtherDirection> others;
        const auto shownTarget = sameAsTarget(direction_);  // its findings are shown
        for (core::Direction dir : core::kAllDirections) {
            if (dir == direction_ || dir == shownTarget) continue;
            switch (directionState(dir)) {
                case DirectionState::Modelled:
                    others.push_back({dir, design_.directions.at(dir)});
                    break;
                case DirectionState::SameAs:
                    break;  // its target's findings
                case DirectionState::NotModelled:
                    others.push_back({dir, std::nullopt});
                    break;
            }
        }
        o.otherDirections = std::move(others);
    }
    requested_ = runner_->request(rubber(), o);
    if (othersPending_ && othersFrom_ == 0) othersFrom_ = requested_;
}

DataPlotDefaults dataPlotDefaults(
    const std::vector<std::shared_ptr<const core::MeasuredData>>& data) {
    constexpr std::size_t kMaxAmplitudes = 8;  // as the plot bar takes
    std::vector<double> amplitudes;
    DataPlotDefaults out;
    // 4 significant digits, as the plot bar shows them (3.483 mm, not 3.48318)
    const auto rounded = [](double v) {
        const double scale = std::pow(10.0, 3 - std::floor(std::log10(v)));
        return std::round(v * scale) / scale;
    };
    const auto add = [&](double measured) {
        if (!(measured > 0.0) || !std::isfinite(measured)) return;
        const double a = rounded(measured);
        for (double b : amplitudes)
            if (std::abs(a - b) <= 0.03 * b) return;
        if (amplitudes.size() < kMaxAmplitudes) amplitudes.push_back(a);
    };
    for (const std::shared_ptr<const core::MeasuredData>& d : data) {
        if (!d) continue;
        for (const core::MeasuredLoop& l : d->loops) {
            add(l.amplitudeMm);
            if (!out.loopFrequencyHz && l.frequencyHz > 0.0 && std::isfinite(l.frequencyHz))
                out.loopFrequencyHz = rounded(l.frequencyHz);
        }
        for (const core::StiffnessPoint& p : d->table) add(p.amplitudeMm);
    }
    if (!amplitudes.empty()) {
        std::sort(amplitudes.begin(), amplitudes.end());
        out.amplitudesMm = std::move(amplitudes);
    }
    return out;
}

void DesignPresenter::applyPlotDefaults() {
    PlotOptions o = chosen_;
    const DataPlotDefaults data = dataPlotDefaults(measured_);
    if (!userAmplitudes_ && data.amplitudesMm) {
        o.amplitudesMm = *data.amplitudesMm;
        // and the direction's own x0, at which its calibration points are marked, so that
        // they sit on a curve too
        const double x0 = core::referenceAmplitudeMm(rubber());
        const bool listed = std::any_of(o.amplitudesMm.begin(), o.amplitudesMm.end(),
                                        [x0](double a) { return std::abs(a - x0) <= 0.03 * x0; });
        if (!listed && x0 > 0.0 && std::isfinite(x0) && o.amplitudesMm.size() < 8) {
            o.amplitudesMm.push_back(x0);
            std::sort(o.amplitudesMm.begin(), o.amplitudesMm.end());
        }
    }
    if (!userFrequency_ && data.loopFrequencyHz) o.loopFrequencyHz = *data.loopFrequencyHz;
    plotOptions_ = std::move(o);
}

void DesignPresenter::setPlotOptions(PlotOptions options) {
    // what differs from the options in use is the user's choice from now on
    if (options.amplitudesMm != plotOptions_.amplitudesMm) {
        userAmplitudes_ = true;
        chosen_.amplitudesMm = options.amplitudesMm;
    }
    if (options.loopFrequencyHz != plotOptions_.loopFrequencyHz) {
        userFrequency_ = true;
        chosen_.loopFrequencyHz = options.loopFrequencyHz;
    }
    chosen_.compareRoutine = options.compareRoutine;
    applyPlotDefaults();
    requestEvaluation();
    emit plotOptionsChanged();
}

void DesignPresenter::setMeasuredData(std::vector<std::shared_ptr<const core::MeasuredData>> data) {
    if (data == measured_) return;
    measured_ = std::move(data);
    const PlotOptions before = plotOptions_;
    applyPlotDefaults();
    requestEvaluation();
    if (before.amplitudesMm != plotOptions_.amplitudesMm ||
        before.loopFrequencyHz != plotOptions_.loopFrequencyHz)
        emit plotOptionsChanged();
}

void DesignPresenter::onEvaluated(std::shared_ptr<const Evaluation> result) {
    if (result->sequence < firstOfDocument_) return;  // a design or direction replaced
    if (othersPending_ && othersFrom_ != 0 && result->otherDirectionIssues &&
        result->sequence >= othersFrom_) {
        otherIssues_ = *result->otherDirectionIssues;
        othersPending_ = false;
    }
    latest_ = result;
    if (result->ok()) lastValid_ = result;
    if (!result->modelled) lastValid_.reset();  // nothing to grey out: no model at all
    emit evaluated(std::move(result));
}

}  // namespace bushing::ui
