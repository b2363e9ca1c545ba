#include "bushing/ui/direction_selector.hpp"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTabBar>
#include <QVBoxLayout>
#include <algorithm>

#include "bushing/core/design/design.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "bushing/ui/input_catalog.hpp"
#include "bushing/ui/parameter_row.hpp"

namespace bushing::ui {

namespace {

constexpr core::BushingType kTypes[] = {core::BushingType::Rubber, core::BushingType::Linear,
                                        core::BushingType::Hydro};

QString qs(std::optional<core::Direction> d) {
    return d ? directionTitle(*d) : QString();
}

// Tabs of two text lines (name, state): the style sizes tabs for one line.
class TwoLineTabBar : public QTabBar {
  public:
    using QTabBar::QTabBar;

  protected:
    QSize tabSizeHint(int index) const override {
        QSize s = QTabBar::tabSizeHint(index);
        s.setHeight(std::max(s.height(), 2 * fontMetrics().lineSpacing() + 12));
        return s;
    }
    QSize minimumTabSizeHint(int index) const override { return tabSizeHint(index); }
};

}  // namespace

DirectionSelector::DirectionSelector(DesignPresenter* presenter, QWidget* parent)
    : QWidget(parent),
      presenter_(presenter),
      tabs_(new TwoLineTabBar(this)),
      state_(new QLabel(this)),
      typeLabel_(new QLabel(QStringLiteral("Type"), this)),
      type_(new QComboBox(this)),
      sameAsLabel_(new QLabel(QStringLiteral("Same as"), this)),
      sameAs_(new QComboBox(this)),
      model_(new QPushButton(QStringLiteral("Model this direction"), this)),
      remove_(new QPushButton(QStringLiteral("Remove"), this)),
      editTarget_(new QPushButton(this)),
      independent_(new QPushButton(QStringLiteral("Make independent"), this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    guardEditor(type_);
    guardEditor(sameAs_);

    tabs_->setObjectName(QStringLiteral("tabs:direction"));
    tabs_->setExpanding(true);
    tabs_->setDrawBase(true);
    tabs_->setUsesScrollButtons(false);
    tabs_->setElideMode(Qt::ElideNone);
    for (core::Direction d : core::kAllDirections) {  // tab i: kAllDirections[i]
        const QString name = directionTitle(d);
        const int index = tabs_->addTab(name);
        tabs_->setTabToolTip(
            index, core::isRotational(d)
                       ? QStringLiteral("Rotation about %1 (deg, N\u00b7mm)").arg(name.back())
                       : QStringLiteral("Translation along %1 (mm, N)").arg(name));
    }
    layout->addWidget(tabs_);

    auto* grid = new QGridLayout;
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(4);
    type_->setObjectName(QStringLiteral("combo:type"));
    for (core::BushingType t : kTypes) type_->addItem(bushingTypeTitle(t));
    type_->setToolTip(QStringLiteral(
        "Bushing type of this direction: rubber (elastic + friction + viscous, from "
        "calibration points), linear (stiffness and damping) or hydro (rubber spring with a "
        "fluid track: a loss-angle peak)."));
    sameAs_->setObjectName(QStringLiteral("combo:same_as"));
    sameAs_->setToolTip(QStringLiteral(
        "Radial symmetry: make this direction the same bushing as another direction of the "
        "same kind; \"own inputs\" gives it a copy to edit."));
    grid->addWidget(typeLabel_, 0, 0);
    grid->addWidget(type_, 0, 1);
    grid->addWidget(sameAsLabel_, 0, 2);
    grid->addWidget(sameAs_, 0, 3);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    layout->addLayout(grid);

    state_->setObjectName(QStringLiteral("label:direction_state"));
    state_->setWordWrap(true);
    state_->setStyleSheet(QStringLiteral("color: #555;"));
    layout->addWidget(state_);

    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    model_->setObjectName(QStringLiteral("button:model_direction"));
    model_->setToolTip(QStringLiteral("Give this direction its own inputs (a default bushing)."));
    remove_->setObjectName(QStringLiteral("button:remove_direction"));
    remove_->setToolTip(QStringLiteral(
        "Stop modelling this direction: it is exported as zero stiffness (with a warning)."));
    editTarget_->setObjectName(QStringLiteral("button:edit_target"));
    editTarget_->setToolTip(QStringLiteral("Show and edit the direction this one follows."));
    independent_->setObjectName(QStringLiteral("button:make_independent"));
    independent_->setToolTip(QStringLiteral(
        "Give this direction its own copy of the inputs it follows, to edit separately."));
    for (QPushButton* b : {model_, editTarget_, independent_, remove_}) buttons->addWidget(b);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    connect(tabs_, &QTabBar::currentChanged, this, [this](int index) {
        if (index >= 0 && index < static_cast<int>(core::kAllDirections.size()))
            presenter_->setCurrentDirection(core::kAllDirections[static_cast<std::size_t>(index)]);
    });
    connect(type_, &QComboBox::activated, this, [this](int index) {
        if (index >= 0 && index < static_cast<int>(std::size(kTypes)))
            presenter_->setDirectionType(kTypes[index]);
    });
    connect(sameAs_, &QComboBox::activated, this, [this](int index) {
        const int target = sameAs_->itemData(index).toInt();  // -1: own inputs
        if (target < 0 || target >= static_cast<int>(core::kAllDirections.size()))
            presenter_->makeIndependent();
        else
            presenter_->setSameAs(core::kAllDirections[static_cast<std::size_t>(target)]);
    });
    connect(model_, &QPushButton::clicked, presenter_, &DesignPresenter::modelDirection);
    connect(remove_, &QPushButton::clicked, presenter_, &DesignPresenter::removeDirection);
    connect(independent_, &QPushButton::clicked, presenter_, &DesignPresenter::makeIndependent);
    connect(editTarget_, &QPushButton::clicked, this, [this] {
        if (const auto target = presenter_->sameAsTarget(presenter_->direction()))
            presenter_->setCurrentDirection(*target);
    });
    connect(presenter_, &DesignPresenter::designChanged, this, &DirectionSelector::refresh);
    connect(presenter_, &DesignPresenter::directionChanged, this, &DirectionSelector::refresh);
    refresh();
}

QString DirectionSelector::tabText(core::Direction direction) const {
    switch (presenter_->directionState(direction)) {
        case DirectionState::Modelled:
            return qs(direction) + QStringLiteral("\n") +
                   bushingTypeTitle(presenter_->design().directions.at(direction).type);
        case DirectionState::SameAs:
            return qs(direction) + QStringLiteral("\n= ") + qs(presenter_->sameAsTarget(direction));
        case DirectionState::NotModelled:
            break;
    }
    return qs(direction) + QStringLiteral("\n\u2014");
}

void DirectionSelector::refresh() {
    const core::Direction current = presenter_->direction();
    const QSignalBlocker blockTabs(tabs_);
    for (int i = 0; i < static_cast<int>(core::kAllDirections.size()); ++i) {
        const core::Direction d = core::kAllDirections[static_cast<std::size_t>(i)];
        const QString text = tabText(d);
        if (tabs_->tabText(i) != text) tabs_->setTabText(i, text);  // no relayout per slider step
        const bool off = presenter_->directionState(d) == DirectionState::NotModelled;
        tabs_->setTabTextColor(i,
                               off ? QColor(140, 140, 140) : palette().color(QPalette::WindowText));
        if (d == current) tabs_->setCurrentIndex(i);
    }
    const DirectionState state = presenter_->directionState();
    const QString name = directionTitle(current);
    const std::optional<core::Direction> targetDirection = presenter_->sameAsTarget(current);
    const QString target = qs(targetDirection);
    const bool rotational = core::isRotational(current);
    const QString kind = rotational ? QStringLiteral("rotational: deg, N\u00b7mm")
                                    : QStringLiteral("translational: mm, N");
    switch (state) {
        case DirectionState::Modelled:
            state_->setText(QStringLiteral("%1 (%2) has its own inputs.").arg(name, kind));
            break;
        case DirectionState::SameAs:
            state_->setText(QStringLiteral("%1 is the same as %2 (radial symmetry): the inputs "
                                           "below are %2's. Edit %2, or make %1 independent.")
                                .arg(name, target));
            break;
        case DirectionState::NotModelled:
            state_->setText(QStringLiteral("%1 (%2) is not modelled: it is exported as zero "
                                           "stiffness.")
                                .arg(name, kind));
            break;
    }
    {
        const QSignalBlocker blockType(type_);
        const core::BushingType t = presenter_->rubber().type;
        for (int i = 0; i < static_cast<int>(std::size(kTypes)); ++i)
            if (kTypes[i] == t) type_->setCurrentIndex(i);
    }
    type_->setEnabled(state == DirectionState::Modelled);
    {
        const QSignalBlocker blockSameAs(sameAs_);
        const std::vector<core::Direction> candidates = presenter_->sameAsCandidates(current);
        QStringList items{QStringLiteral("own inputs")};
        for (core::Direction c : candidates) items << directionTitle(c);
        QStringList shownItems;
        for (int i = 0; i < sameAs_->count(); ++i) shownItems << sameAs_->itemText(i);
        if (shownItems != items) {  // item data: the direction's index, -1 for own inputs
            sameAs_->clear();
            sameAs_->addItem(items.front(), -1);
            for (core::Direction c : candidates)
                sameAs_->addItem(directionTitle(c), core::directionIndex(c));
        }
        sameAs_->setCurrentIndex(std::max(
            0, sameAs_->findData(targetDirection ? core::directionIndex(*targetDirection) : -1)));
    }
    sameAs_->setEnabled(state != DirectionState::NotModelled && sameAs_->count() > 1);
    model_->setVisible(state == DirectionState::NotModelled);
    remove_->setVisible(state != DirectionState::NotModelled);
    editTarget_->setVisible(state == DirectionState::SameAs);
    editTarget_->setText(QStringLiteral("Edit %1").arg(target));
    independent_->setVisible(state == DirectionState::SameAs);
}

}  // namespace bushing::ui
