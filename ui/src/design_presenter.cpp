#include "bushing/ui/design_presenter.hpp"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include "bushing/core/errors.hpp"
#include "bushing/ui/evaluation_runner.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "edit_commands.hpp"

namespace bushing::ui {

std::string editedDirection(const core::Design& d) {
    const auto rubber = [&](const std::string& name) {
        const auto it = d.directions.find(name);
        return it != d.directions.end() && it->second.type == core::BushingType::Rubber;
    };
    if (rubber("x")) return "x";
    for (const char* name : core::kDirectionNames)  // file order
        if (rubber(name)) return name;
    return {};
}

DesignPresenter::DesignPresenter(QObject* parent)
    : QObject(parent), runner_(new EvaluationRunner(this)) {
    connect(runner_, &EvaluationRunner::evaluated, this, &DesignPresenter::onEvaluated);
    connect(&undo_, &QUndoStack::cleanChanged, this, &DesignPresenter::documentChanged);
    replaceDesign(core::defaultDesign(), QString());
}

DesignPresenter::~DesignPresenter() = default;

const core::RubberDesign& DesignPresenter::rubber() const {
    return design_.directions.at(direction_);
}

core::RubberDesign& DesignPresenter::editableRubber() {
    return design_.directions.at(direction_);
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
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = QStringLiteral("Cannot open %1: %2").arg(path, file.errorString());
        return false;
    }
    const QByteArray bytes = file.readAll();
    try {
        core::Design d = core::parseDesign(bytes.toStdString(), path.toStdString());
        if (editedDirection(d).empty()) {
            if (error)
                *error = QStringLiteral(
                             "%1: this version of the designer edits rubber directions, "
                             "and the design has none (linear and hydro directions "
                             "come with a later version).")
                             .arg(path);
            return false;
        }
        replaceDesign(std::move(d), QFileInfo(path).absoluteFilePath());
        return true;
    } catch (const core::InputError& e) {
        if (error) *error = QString::fromStdString(e.what());
    } catch (const std::exception& e) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what()));
    }
    return false;
}

bool DesignPresenter::saveFile(const QString& path, QString* error) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error) *error = QStringLiteral("Cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    const std::string json = core::designToJson(design_);
    const auto size = static_cast<qint64>(json.size());
    if (file.write(json.data(), size) != size || !file.commit()) {
        if (error) *error = QStringLiteral("Cannot write %1: %2").arg(path, file.errorString());
        file.cancelWriting();
        return false;
    }
    filePath_ = QFileInfo(path).absoluteFilePath();
    undo_.setClean();
    emit documentChanged();
    return true;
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

QString DesignPresenter::adamsBusText(const core::BusExportOptions& options,
                                      QString* error) const {
    return exportText([&] { return core::exportBusFile(design_, options); }, error);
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
    if (!findInput(key)) return;
    const double before = this->value(key);
    core::RubberDesign probe = rubber();
    setInputValue(probe, key, value);
    const double after = inputValue(probe, key);
    if (after == before) return;
    undo_.push(new SetInputCommand(this, key, before, after, editSession_));
}

void DesignPresenter::finishEdit() {
    ++editSession_;
}

void DesignPresenter::setRoutine(core::Routine routine) {
    if (routine == rubber().routine) return;
    ++editSession_;
    undo_.push(new SetRoutineCommand(this, rubber().routine, routine));
}

void DesignPresenter::setName(const QString& name) {
    const std::string after = name.toStdString();
    if (after == design_.name) return;
    undo_.push(new SetNameCommand(this, design_.name, after, editSession_));
}

void DesignPresenter::setDesign(core::Design design, const QString& undoText) {
    if (editedDirection(design).empty()) return;  // nothing the window could edit
    ++editSession_;
    undo_.push(new SetDesignCommand(this, design_, std::move(design), undoText));
    ++editSession_;
}

void DesignPresenter::applyDesign(const core::Design& design) {
    design_ = design;
    const auto it = design_.directions.find(direction_);
    if (it == design_.directions.end() || it->second.type != core::BushingType::Rubber)
        direction_ = editedDirection(design_);
    changed();
}

void DesignPresenter::applyValue(const std::string& key, double value) {
    setInputValue(editableRubber(), key, value);
    changed();
}

void DesignPresenter::applyRoutine(core::Routine routine) {
    editableRubber().routine = routine;
    changed();
}

void DesignPresenter::applyName(const std::string& name) {
    design_.name = name;
    emit designChanged();
}

void DesignPresenter::replaceDesign(core::Design design, const QString& path) {
    design_ = std::move(design);
    direction_ = editedDirection(design_);
    filePath_ = path;
    undo_.clear();
    ++editSession_;
    lastValid_.reset();
    latest_.reset();
    changed();
    firstOfDocument_ = requested_;
    emit documentChanged();
}

void DesignPresenter::changed() {
    requested_ = runner_->request(rubber(), plotOptions_);
    emit designChanged();
}

void DesignPresenter::setPlotOptions(PlotOptions options) {
    plotOptions_ = std::move(options);
    requested_ = runner_->request(rubber(), plotOptions_);
    emit plotOptionsChanged();
}

void DesignPresenter::onEvaluated(std::shared_ptr<const Evaluation> result) {
    if (result->sequence < firstOfDocument_) return;  // a design that was replaced
    latest_ = result;
    if (result->ok()) lastValid_ = result;
    emit evaluated(std::move(result));
}

}  // namespace bushing::ui
