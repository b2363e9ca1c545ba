#include "bushing/ui/input_panel.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QVBoxLayout>

#include "bushing/core/design/design.hpp"
#include "bushing/core/evaluation/direction_text.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/direction_selector.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "bushing/ui/parameter_row.hpp"

namespace bushing::ui {

InputPanel::InputPanel(DesignPresenter* presenter, QWidget* parent)
    : QWidget(parent),
      presenter_(presenter),
      name_(new QLineEdit(this)),
      selector_(new DirectionSelector(presenter, this)),
      form_(nullptr),
      routine_(new QComboBox(this)),
      routineHelp_(new QLabel(this)),
      damping_(new QComboBox(this)),
      elasticKind_(new QComboBox(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->setSpacing(8);

    auto* bushing = new QGroupBox(QStringLiteral("Bushing"), this);
    form_ = new QFormLayout(bushing);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    name_->setObjectName(QStringLiteral("edit:name"));
    name_->setPlaceholderText(QStringLiteral("bushing name"));
    name_->setToolTip(QStringLiteral(
        "Name of the bushing, kept in the design file and shown in the window title."));
    form_->addRow(QStringLiteral("Name"), name_);
    form_->addRow(selector_);
    routine_->setObjectName(QStringLiteral("combo:routine"));
    for (core::Routine r : core::allRoutines()) routine_->addItem(routineTitle(r));
    routine_->setToolTip(QStringLiteral(
        "Calibration routine: how the calibration points become model parameters. exact "
        "reproduces all four calibration numbers; the others follow the thesis."));
    form_->addRow(QStringLiteral("Routine"), routine_);
    routineHelp_->setWordWrap(true);
    routineHelp_->setStyleSheet(QStringLiteral("color: #555;"));
    form_->addRow(routineHelp_);
    damping_->setObjectName(QStringLiteral("combo:linear_damping"));
    damping_->addItem(QStringLiteral("loss angle at a frequency"));
    damping_->addItem(QStringLiteral("damping coefficient c"));
    damping_->setToolTip(QStringLiteral(
        "How the damping of the linear bushing is entered: as the loss angle a test report "
        "gives at a frequency, or as the coefficient c. Switching converts the value."));
    form_->addRow(QStringLiteral("Damping"), damping_);
    layout->addWidget(bushing);

    QGroupBox* group = nullptr;
    QGridLayout* grid = nullptr;
    int gridRow = 0;
    for (const InputSpec& spec : inputCatalog()) {
        if (!group || group->title() != spec.group) {
            group = new QGroupBox(spec.group, this);
            grid = new QGridLayout(group);
            grid->setHorizontalSpacing(6);
            grid->setVerticalSpacing(4);
            grid->setColumnStretch(2, 1);
            layout->addWidget(group);
            groups_.emplace_back(group, spec.type);
            gridRow = 0;
            if (spec.key.starts_with("elastic.")) {  // the kind heads the elastic group
                auto* label = new QLabel(QStringLiteral("Curve"), group);
                label->setBuddy(elasticKind_);
                elasticKind_->setParent(group);
                grid->addWidget(label, gridRow, 1);
                grid->addWidget(elasticKind_, gridRow++, 2, 1, 3);
            }
        }
        auto* row = new ParameterRow(spec, grid, gridRow++, group);
        rows_.push_back(row);
        connect(row, &ParameterRow::edited, presenter_, &DesignPresenter::setValue);
        connect(row, &ParameterRow::editFinished, presenter_, &DesignPresenter::finishEdit);
    }
    layout->addStretch(1);
    elasticKind_->setObjectName(QStringLiteral("combo:elastic_kind"));
    for (core::ElasticKind k : kElasticKinds) elasticKind_->addItem(elasticKindTitle(k));
    elasticKind_->setToolTip(QStringLiteral(
        "The static curve: the thesis's polynomial (the same on both sides), the polynomial "
        "with its own hardening and cap per side, or a table of measured points (edited beside "
        "the static plot, or File \u2192 Import Static Curve\u2026)."));
    for (QWidget* w : {static_cast<QWidget*>(name_), static_cast<QWidget*>(routine_),
                       static_cast<QWidget*>(damping_), static_cast<QWidget*>(elasticKind_)})
        guardEditor(w);
    connect(elasticKind_, &QComboBox::activated, this, [this](int index) {
        if (index >= 0 && index < static_cast<int>(kElasticKinds.size()))
            presenter_->setElasticKind(kElasticKinds[static_cast<std::size_t>(index)]);
    });

    connect(name_, &QLineEdit::textEdited, presenter_, &DesignPresenter::setName);
    connect(name_, &QLineEdit::editingFinished, presenter_, &DesignPresenter::finishEdit);
    connect(routine_, &QComboBox::activated, this, [this](int index) {
        const auto routines = core::allRoutines();
        if (index >= 0 && index < static_cast<int>(routines.size()))
            presenter_->setRoutine(routines[static_cast<std::size_t>(index)]);
    });
    connect(damping_, &QComboBox::activated, this,
            [this](int index) { presenter_->setLinearByLossAngle(index == 0); });
    connect(presenter_, &DesignPresenter::designChanged, this, &InputPanel::refresh);
    connect(presenter_, &DesignPresenter::evaluated, this,
            [this](const std::shared_ptr<const Evaluation>& e) { showIssues(*e); });
    refresh();
}

ParameterRow* InputPanel::row(const std::string& key) const {
    for (ParameterRow* r : rows_)
        if (r->spec().key == key) return r;
    return nullptr;
}

bool InputPanel::isRowShown(const std::string& key) const {
    const ParameterRow* r = row(key);
    if (!r) return false;
    for (const auto& [group, type] : groups_)
        if (group->title() == r->spec().group) return !group->isHidden() && r->isShown();
    return false;
}

void InputPanel::focusInput(const std::string& key) {
    // "directions.z.calibration.k_dyn" (a finding of another direction): show z first.
    const std::string prefix = "directions.";
    if (key.rfind(prefix, 0) == 0) {
        const auto dot = key.find('.', prefix.size());
        if (dot == std::string::npos) return;
        if (const auto d = core::directionFromName(key.substr(prefix.size(), dot - prefix.size())))
            presenter_->setCurrentDirection(*d);
        focusInput(key.substr(dot + 1));
        return;
    }
    if (ParameterRow* r = row(key)) r->focusEditor();
}

void InputPanel::refresh() {
    const core::DirectionDesign& d = presenter_->rubber();
    const DirectionState state = presenter_->directionState();
    const core::Direction direction = presenter_->direction();
    const bool rotational = core::isRotational(direction);
    const QString name = QString::fromStdString(presenter_->design().name);
    if (name_->text() != name) name_->setText(name);

    const bool rubber = d.type == core::BushingType::Rubber;
    const bool shown = state != DirectionState::NotModelled;
    form_->setRowVisible(routine_, shown && rubber);
    form_->setRowVisible(routineHelp_, shown && rubber);
    form_->setRowVisible(damping_, shown && d.type == core::BushingType::Linear);
    routine_->setEnabled(state == DirectionState::Modelled);
    damping_->setEnabled(state == DirectionState::Modelled);
    damping_->setCurrentIndex(d.linear.byLossAngle ? 0 : 1);
    const auto routines = core::allRoutines();
    for (std::size_t i = 0; i < routines.size(); ++i)
        if (routines[i] == d.routine) routine_->setCurrentIndex(static_cast<int>(i));
    routineHelp_->setText(routineDescription(d.routine));
    elasticKind_->setEnabled(state == DirectionState::Modelled);
    for (std::size_t i = 0; i < kElasticKinds.size(); ++i)
        if (kElasticKinds[i] == d.elastic.kind) elasticKind_->setCurrentIndex(static_cast<int>(i));
    for (const auto& [group, type] : groups_) group->setVisible(shown && type == d.type);

    const std::string_view routine = core::routineName(d.routine);
    const QString routineText =
        QString::fromUtf8(routine.data(), static_cast<qsizetype>(routine.size()));
    const auto targetDirection = presenter_->sameAsTarget(direction);
    const QString target = targetDirection ? directionTitle(*targetDirection) : QString();
    for (ParameterRow* r : rows_) {
        const std::string& key = r->spec().key;
        r->setUnit(inputUnit(r->spec(), rotational));
        r->setValue(inputValue(d, key));
        QString whyNot;
        bool used = inputUsed(d, key);
        if (!used && rubber)
            whyNot = QStringLiteral("Not used by the %1 routine.").arg(routineText);
        else if (!used && d.type == core::BushingType::Linear)
            whyNot = QStringLiteral("Not used: the damping is entered the other way.");
        if (state == DirectionState::SameAs) {
            used = false;
            whyNot = QStringLiteral("%1 follows %2: edit %2 or make %1 independent.")
                         .arg(directionTitle(direction), target);
        }
        // the elastic group shows the rows of its curve's kind only (the others are another
        // curve's, not inputs this one leaves out)
        if (key.starts_with("elastic.")) r->setShown(core::elasticKindReads(d.elastic.kind, key));
        r->setUsed(used, whyNot);
        const core::InputProvenance* origin = d.provenanceOf(key);
        r->setOrigin(
            origin && shown && inputUsed(d, key) ? origin->origin : core::InputOrigin::Entered,
            origin ? QString::fromStdString(origin->note) : QString());
    }
}

void InputPanel::showIssues(const Evaluation& e) {
    for (ParameterRow* r : rows_) {
        std::optional<core::Severity> worst;
        QStringList messages;
        for (const core::Issue& issue : e.calibration.issues) {
            bool names = false;
            for (const std::string& k : issue.inputs) names = names || k == r->spec().key;
            if (!names) continue;
            messages << panelNotation(core::inDirectionUnits(issue.message, e.direction));
            if (!worst || issue.severity == core::Severity::Error) worst = issue.severity;
        }
        r->setIssue(worst, messages.join(QStringLiteral("\n\n")));
    }
}

}  // namespace bushing::ui
