// Issue 24 in the designer: the elastic curve's kind (polynomial, polynomial-asymmetric,
// table) in the input panel, the table beside the static plot (each edit one undo step),
// its points on the plot, the validity panel naming a bad row, and File > Import Static
// Curve (a slow test's branch as it is, a quasi-static loop's centre line after a question).
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QGroupBox>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <cmath>

#include "bushing/ui/input_catalog.hpp"
#include "bushing/ui/input_panel.hpp"
#include "bushing/ui/issue_list.hpp"
#include "bushing/ui/static_table_editor.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

using test::ShownWindow;
using test::waitForEvaluation;

core::ElasticKind kindOf(ShownWindow& s) {
    return s.w.presenter()->rubber().elastic.kind;
}
const std::vector<core::ElasticPoint>& tableOf(ShownWindow& s) {
    return s.w.presenter()->rubber().elastic.table;
}

// The kind chosen in the panel's combo box, as a user picks it.
void chooseKind(ShownWindow& s, core::ElasticKind kind) {
    QComboBox* box = s.w.inputPanel()->elasticKindBox();
    for (std::size_t i = 0; i < kElasticKinds.size(); ++i)
        if (kElasticKinds[i] == kind) {
            box->setCurrentIndex(static_cast<int>(i));
            emit box->activated(static_cast<int>(i));
        }
    EXPECT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
}

StaticTableEditor* editor(ShownWindow& s) {
    return s.w.plotPanel()->tableEditor();
}

const Series* seriesNamed(const PlotView* p, const QString& name) {
    for (const Series& series : p->content().series)
        if (series.name == name) return &series;
    return nullptr;
}

// Message boxes answered by a timer as a user would (Yes to a question), their texts kept.
struct Answers {
    QStringList texts;
    QTimer timer;
    explicit Answers(QMessageBox::StandardButton answer) {
        timer.setInterval(20);
        QObject::connect(&timer, &QTimer::timeout, [this, answer] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                texts << box->text();
                // as clicked: question() reads the button clicked, not the result code
                if (QAbstractButton* b = box->button(answer))
                    b->click();
                else
                    box->done(answer);
            }
        });
        timer.start();
    }
};

QString writeFile(const QTemporaryDir& dir, const char* name, const std::string& text) {
    const QString path = dir.filePath(QString::fromLatin1(name));
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text.data(), static_cast<qint64>(text.size()));
    return path;
}

double curveN(double x) {  // the test's static curve
    return 400.0 * x + 15.0 * x * x * x + 30.0 * x * x;
}

}  // namespace

TEST(StaticCurveTable, KindSwitchShowsItsInputsAndIsOneUndoStep) {
    ShownWindow s;
    QUndoStack* undo = s.w.presenter()->undoStack();
    InputPanel* panel = s.w.inputPanel();
    ASSERT_EQ(kindOf(s), core::ElasticKind::Polynomial);
    EXPECT_TRUE(panel->isRowShown("elastic.x1"));
    EXPECT_FALSE(panel->isRowShown("elastic.x1_neg"));
    EXPECT_FALSE(panel->isRowShown("elastic.scale_pos"));
    EXPECT_FALSE(editor(s)->isVisible());

    chooseKind(s, core::ElasticKind::PolynomialAsymmetric);
    EXPECT_EQ(kindOf(s), core::ElasticKind::PolynomialAsymmetric);
    EXPECT_TRUE(panel->isRowShown("elastic.x1_neg"));
    EXPECT_TRUE(panel->isRowShown("elastic.kmax_neg"));
    // each side's onsets marked on the static plot
    const PlotView* plot = s.plot("plot:static");
    const double x1Neg = s.w.presenter()->rubber().elastic.x1NegMm;
    bool negativeOnset = false;
    for (const ReferenceLine& l : plot->content().lines) negativeOnset |= l.value == -x1Neg;
    EXPECT_TRUE(negativeOnset);

    const int before = undo->count();
    chooseKind(s, core::ElasticKind::Table);
    EXPECT_EQ(undo->count(), before + 1);
    ASSERT_EQ(kindOf(s), core::ElasticKind::Table);
    // the table starts from the curve it replaces: 21 points over the plot's range, through 0
    const std::vector<core::ElasticPoint> table = tableOf(s);
    ASSERT_EQ(table.size(), static_cast<std::size_t>(DesignPresenter::kTableSamples));
    EXPECT_DOUBLE_EQ(table[10].deflectionMm, 0.0);
    EXPECT_NEAR(table[10].forceN, 0.0, 1e-9);
    for (std::size_t i = 1; i < table.size(); ++i) EXPECT_GT(table[i].forceN, table[i - 1].forceN);
    EXPECT_TRUE(panel->isRowShown("elastic.scale_pos"));
    EXPECT_TRUE(panel->isRowShown("elastic.scale_neg"));
    EXPECT_FALSE(panel->isRowShown("elastic.x1"));
    EXPECT_FALSE(panel->isRowShown("elastic.k"));
    EXPECT_TRUE(editor(s)->isVisible());
    EXPECT_EQ(editor(s)->table()->rowCount(), static_cast<int>(table.size()));
    EXPECT_EQ(panel->elasticKindBox()->currentIndex(), 2);
    // the points on the static plot, where the curve passes through them
    const Series* points = seriesNamed(plot, QStringLiteral("table points"));
    ASSERT_NE(points, nullptr);
    ASSERT_EQ(points->x.size(), table.size());
    EXPECT_NEAR(points->y.back(), table.back().forceN, 1e-9 * std::abs(table.back().forceN));

    undo->undo();
    s.settle();
    EXPECT_EQ(kindOf(s), core::ElasticKind::PolynomialAsymmetric);
    EXPECT_TRUE(tableOf(s).empty());
    EXPECT_FALSE(editor(s)->isVisible());
    EXPECT_EQ(panel->elasticKindBox()->currentIndex(), 1);
    undo->redo();
    s.settle();
    EXPECT_EQ(kindOf(s), core::ElasticKind::Table);
    EXPECT_EQ(tableOf(s), table);
    EXPECT_TRUE(editor(s)->isVisible());
}

TEST(StaticCurveTable, EveryCellEditIsOneUndoStep) {
    ShownWindow s;
    chooseKind(s, core::ElasticKind::Table);
    QUndoStack* undo = s.w.presenter()->undoStack();
    QTableWidget* t = editor(s)->table();
    const std::vector<core::ElasticPoint> original = tableOf(s);
    const int before = undo->count();

    t->item(3, 1)->setText(QStringLiteral("-1234,5"));  // a decimal comma reads too
    EXPECT_EQ(undo->count(), before + 1);
    EXPECT_DOUBLE_EQ(tableOf(s)[3].forceN, -1234.5);
    t->item(4, 0)->setText(QStringLiteral(" -1.9 "));
    EXPECT_EQ(undo->count(), before + 2);
    EXPECT_DOUBLE_EQ(tableOf(s)[4].deflectionMm, -1.9);
    // what is not a number changes nothing and shows the value again
    t->item(5, 1)->setText(QStringLiteral("abc"));
    EXPECT_EQ(undo->count(), before + 2);
    EXPECT_EQ(tableOf(s)[5].forceN, original[5].forceN);
    EXPECT_EQ(t->item(5, 1)->text(), QString::number(original[5].forceN, 'g', 7));

    undo->undo();
    EXPECT_DOUBLE_EQ(tableOf(s)[4].deflectionMm, original[4].deflectionMm);
    EXPECT_DOUBLE_EQ(tableOf(s)[3].forceN, -1234.5);
    EXPECT_EQ(parseTableNumber(t->item(4, 0)->text()),
              parseTableNumber(QString::number(original[4].deflectionMm, 'g', 7)));
    undo->undo();
    EXPECT_EQ(tableOf(s), original);
    undo->redo();
    undo->redo();
    EXPECT_DOUBLE_EQ(tableOf(s)[3].forceN, -1234.5);
    EXPECT_DOUBLE_EQ(tableOf(s)[4].deflectionMm, -1.9);

    // rows added half-way to the next point and removed, each one step
    t->setCurrentCell(0, 0);
    editor(s)->addButton()->click();
    ASSERT_EQ(tableOf(s).size(), original.size() + 1);
    EXPECT_DOUBLE_EQ(tableOf(s)[1].deflectionMm,
                     0.5 * (original[0].deflectionMm + original[1].deflectionMm));
    EXPECT_EQ(t->rowCount(), static_cast<int>(original.size()) + 1);
    t->setCurrentCell(1, 0);
    editor(s)->removeButton()->click();
    EXPECT_EQ(tableOf(s).size(), original.size());
    EXPECT_EQ(undo->count(), before + 4);
    undo->undo();
    EXPECT_EQ(tableOf(s).size(), original.size() + 1);
}

TEST(StaticCurveTable, ValidityPanelNamesTheRowOfANonIncreasingTable) {
    ShownWindow s;
    chooseKind(s, core::ElasticKind::Table);
    const std::vector<core::ElasticPoint> table = tableOf(s);
    // row 7 at row 6's deflection
    editor(s)->table()->item(6, 0)->setText(QString::number(table[5].deflectionMm, 'g', 17));
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    const IssueList* issues = s.w.issueList();
    bool named = false;
    for (int i = 0; i < issues->issueCount(); ++i)
        named |= issues->issueText(i).contains(QStringLiteral("row 7"));
    EXPECT_TRUE(named) << issues->summary().toStdString();
    // activating the finding goes to the row it names
    editor(s)->table()->setCurrentCell(0, 0);
    emit s.w.issueList()->inputActivated("elastic.table");
    EXPECT_EQ(editor(s)->table()->currentRow(), 6);
    // the plot stays up (the elastic curve of a broken table is drawn or left out, no crash)
    EXPECT_NE(s.plot("plot:static"), nullptr);
    s.w.presenter()->undoStack()->undo();
    ASSERT_TRUE(waitForEvaluation(*s.w.presenter()));
    s.settle();
    for (int i = 0; i < issues->issueCount(); ++i)
        EXPECT_FALSE(issues->issueText(i).contains(QStringLiteral("elastic table")));
}

TEST(StaticCurveTable, ImportsASlowTestAndOffersALoopsCentreLine) {
    QTemporaryDir dir;
    ShownWindow s;
    // a slow test, loading from -3 to +3 mm, force in kN
    std::string slow = "# slow test\nDeflection [mm],Force [kN]\n";
    for (int i = 0; i <= 12; ++i) {
        const double x = -3.0 + 0.5 * i;
        slow += std::to_string(x) + "," + std::to_string(curveN(x) / 1000.0) + "\n";
    }
    {
        Answers answers(QMessageBox::Yes);
        ASSERT_TRUE(s.w.importStaticCurve(writeFile(dir, "slow.csv", slow)));
        EXPECT_TRUE(answers.texts.isEmpty());  // a branch is taken as it is
    }
    s.settle();
    ASSERT_EQ(kindOf(s), core::ElasticKind::Table);
    ASSERT_EQ(tableOf(s).size(), 13u);
    EXPECT_NEAR(tableOf(s)[12].forceN, curveN(3.0), 1e-2);
    EXPECT_TRUE(editor(s)->isVisible());
    s.w.presenter()->undoStack()->undo();
    EXPECT_EQ(kindOf(s), core::ElasticKind::Polynomial);

    // a quasi-static loop: the curve +-40 N of friction, three cycles
    std::string loop = "time [s],disp [mm],force [N]\n";
    for (int i = 0; i <= 1200; ++i) {
        const double ph = 2.0 * 3.14159265358979 * i / 400.0;
        const double x = 3.0 * std::sin(ph);
        loop += std::to_string(i * 0.1) + "," + std::to_string(x) + "," +
                std::to_string(curveN(x) + (std::cos(ph) >= 0 ? 40.0 : -40.0)) + "\n";
    }
    const QString loopPath = writeFile(dir, "loop.csv", loop);
    {
        Answers answers(QMessageBox::No);  // declined: nothing changes
        EXPECT_FALSE(s.w.importStaticCurve(loopPath));
        ASSERT_EQ(answers.texts.size(), 1);
        EXPECT_TRUE(answers.texts[0].contains(QStringLiteral("centre line")));
    }
    EXPECT_EQ(kindOf(s), core::ElasticKind::Polynomial);
    {
        Answers answers(QMessageBox::Yes);
        ASSERT_TRUE(s.w.importStaticCurve(loopPath));
    }
    s.settle();
    ASSERT_EQ(kindOf(s), core::ElasticKind::Table);
    ASSERT_GE(tableOf(s).size(), 21u);
    ASSERT_LE(tableOf(s).size(), 31u);
    for (const core::ElasticPoint& p : tableOf(s))  // the friction is gone
        EXPECT_NEAR(p.forceN, curveN(p.deflectionMm), 0.01 * curveN(3.0)) << p.deflectionMm;

    // a file without a force column is refused with the importer's message
    {
        Answers answers(QMessageBox::Ok);
        EXPECT_FALSE(
            s.w.importStaticCurve(writeFile(dir, "bad.csv", "time,disp\n0,1\n1,2\n2,3\n")));
        ASSERT_EQ(answers.texts.size(), 1);
        EXPECT_TRUE(answers.texts[0].contains(QStringLiteral("force")))
            << answers.texts[0].toStdString();
    }
    EXPECT_EQ(kindOf(s), core::ElasticKind::Table);
}

}  // namespace bushing::ui
namespace bushing::ui {
// The rows a kind does not read take no room: the scale rows follow the kind's box directly
// (an origin tag keeps its width when hidden; a hidden row's must not keep its height).
TEST(StaticCurveTable, HiddenRowsTakeNoRoom) {
    test::ShownWindow s;
    s.w.presenter()->setElasticKind(core::ElasticKind::Table);
    s.settle();
    const QComboBox* box = s.w.inputPanel()->elasticKindBox();
    const auto* spin =
        s.w.inputPanel()->findChild<QWidget*>(QStringLiteral("spin:elastic.scale_pos"));
    ASSERT_NE(spin, nullptr);
    const int gap = spin->mapTo(s.w.inputPanel(), QPoint()).y() -
                    box->mapTo(s.w.inputPanel(), QPoint(0, box->height())).y();
    EXPECT_LT(gap, 2 * box->height()) << gap;
}

// A rotational direction's table reads in deg and N*mm, and a translational test (mm, N) is
// not imported into it.
TEST(StaticCurveTable, RotationalTableUnitsAndTestsOfTheOtherKind) {
    QTemporaryDir dir;
    test::ShownWindow s;
    s.showDirection(core::Direction::Rx);
    s.w.presenter()->setDirectionType(core::BushingType::Rubber);
    s.settle();
    s.w.presenter()->setElasticKind(core::ElasticKind::Table);
    s.settle();
    ASSERT_TRUE(s.w.plotPanel()->tableEditor()->isVisible());
    QTableWidget* t = s.w.plotPanel()->tableEditor()->table();
    EXPECT_TRUE(t->horizontalHeaderItem(0)->text().contains(QStringLiteral("[deg]")));
    EXPECT_TRUE(t->horizontalHeaderItem(1)->text().contains(QStringLiteral("N\u00b7mm")))
        << t->horizontalHeaderItem(1)->text().toStdString();
    const std::vector<core::ElasticPoint> before = s.w.presenter()->rubber().elastic.table;
    const QString path = dir.filePath(QStringLiteral("mm.csv"));
    {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("disp [mm],force [N]\n-1,-500\n0,0\n1,500\n2,1100\n");
    }
    QStringList texts;
    QTimer timer;
    timer.setInterval(20);
    QObject::connect(&timer, &QTimer::timeout, [&texts] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            texts << box->text();
            box->done(QMessageBox::Ok);
        }
    });
    timer.start();
    EXPECT_FALSE(s.w.importStaticCurve(path));
    ASSERT_EQ(texts.size(), 1);
    EXPECT_TRUE(texts[0].contains(QStringLiteral("rx"))) << texts[0].toStdString();
    EXPECT_EQ(s.w.presenter()->rubber().elastic.table, before);
}
}  // namespace bushing::ui
