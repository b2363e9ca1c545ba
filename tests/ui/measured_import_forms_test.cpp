// The import dialog with rig files as they come: the metadata lines skipped before the
// header are shown, and when no row names the roles the user picks the header line and
// maps the columns.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <cmath>

#include "bushing/ui/measured_import_dialog.hpp"
#include "ui_test_support.hpp"

using namespace bushing;
using bushing::ui::ColumnRole;
using bushing::ui::MeasuredImportDialog;

namespace {

QString form(const char* name) {
    return QStringLiteral(BUSHING_UI_SOURCE_DIR "/resources/examples/forms/") +
           QString::fromLatin1(name);
}

TEST(MeasuredImportForms, ThePreambleIsShownAndTheHeaderFound) {
    MeasuredImportDialog d;
    ASSERT_TRUE(d.load(form("metadata_preamble.csv")));
    ASSERT_TRUE(d.model().ok()) << d.model().error().toStdString();
    EXPECT_EQ(d.model().data()->headerLine, 7);
    EXPECT_EQ(d.headerLineBox()->value(), 0);  // automatic
    const QString skipped = d.preambleView()->toPlainText();
    EXPECT_TRUE(skipped.contains(QStringLiteral("2: Rig: servo-hydraulic")))
        << skipped.toStdString();
    EXPECT_TRUE(skipped.contains(QStringLiteral("Temperature: 23 \u00b0C")));
    EXPECT_EQ(d.roleCombo(ColumnRole::Time)->findText(QStringLiteral("time [s]")), 1);
}

TEST(MeasuredImportForms, TheUserPicksTheHeaderLineAndMapsTheColumns) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("channels.csv"));
    QByteArray text = "Kanal A;Kanal B;Kanal C\nCH1;CH2;CH3\n";
    for (int k = 0; k <= 256; ++k) {
        const double x = std::sin(2.0 * 3.141592653589793 * k / 64.0);
        text += QByteArray::number(k / 320.0, 'g', 10).replace('.', ',') + ';' +
                QByteArray::number(x, 'g', 12).replace('.', ',') + ';' +
                QByteArray::number(1000.0 * x, 'g', 12).replace('.', ',') + '\n';
    }
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    f.close();

    MeasuredImportDialog d;
    ASSERT_TRUE(d.load(path));
    EXPECT_FALSE(d.model().ok());
    EXPECT_FALSE(d.model().preview().headerFound);
    auto* note = d.findChild<QLabel*>(QStringLiteral("headerNote"));
    ASSERT_NE(note, nullptr);
    EXPECT_TRUE(note->text().contains(QStringLiteral("pick the header line")));
    auto* ok = d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    EXPECT_FALSE(ok->isEnabled());

    d.headerLineBox()->setValue(2);
    EXPECT_EQ(d.model().preview().header.front(), "CH1");
    EXPECT_TRUE(d.preambleView()->toPlainText().contains(QStringLiteral("1: Kanal A;Kanal B")));
    const std::pair<ColumnRole, const char*> mapping[] = {
        {ColumnRole::Time, "CH1"}, {ColumnRole::Displacement, "CH2"}, {ColumnRole::Force, "CH3"}};
    for (const auto& [role, column] : mapping) {
        QComboBox* combo = d.roleCombo(role);
        const int index = combo->findText(QString::fromLatin1(column));
        ASSERT_GT(index, 0) << column;
        combo->setCurrentIndex(index);
    }
    ASSERT_TRUE(d.model().ok()) << d.model().error().toStdString();
    EXPECT_TRUE(ok->isEnabled());
    const core::MeasuredLoop& loop = d.model().data()->loops.at(0);
    EXPECT_NEAR(loop.amplitudeMm, 1.0, 1e-3);
    EXPECT_NEAR(loop.frequencyHz, 5.0, 1e-3);
}

// A writer of the rig file `name`: a header, then one 5 Hz, 1 mm sine of 257 rows t, x, F
// (t, x, x, F: `twoLengths`), the row `repeat` (if any) logged twice.
QString rigFile(const QTemporaryDir& dir, const char* name, const QByteArray& header,
                int repeat = -1, bool twoLengths = false) {
    const QString path = dir.filePath(QString::fromLatin1(name));
    QByteArray text = header + '\n';
    for (int k = 0; k <= 256; ++k) {
        const double x = std::sin(2.0 * 3.141592653589793 * k / 64.0);
        const QByteArray row = QByteArray::number(k / 320.0, 'g', 10) + ',' +
                               QByteArray::number(x, 'g', 12) + ',' +
                               (twoLengths ? QByteArray::number(x, 'g', 12) + ',' : QByteArray()) +
                               QByteArray::number(1000.0 * x, 'g', 12) + '\n';
        text += row;
        if (k == repeat) text += row;
    }
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return path;
}

// A header of a testing machine's words reads by them; rows of one time stamp merge, and
// the detection says how many.
TEST(MeasuredImportForms, MachineWordsReadAndRepeatedTimeStampsAreSaid) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    MeasuredImportDialog d;
    ASSERT_TRUE(d.load(rigFile(dir, "utm.csv", "Zeit [s],Standardweg [mm],Standardkraft [N]", 16)));
    ASSERT_TRUE(d.model().ok()) << d.model().error().toStdString();
    EXPECT_EQ(d.model().detectedColumn(ColumnRole::Displacement), "Standardweg [mm]");
    EXPECT_EQ(d.model().data()->mergedRows, 1u);
    EXPECT_TRUE(d.model().detectionText().contains(
        QStringLiteral("1 row with the time stamp of the row before merged")))
        << d.model().detectionText().toStdString();
}

// Two candidates for a role: the dialog says which and that its columns pick one; picking
// one in its Displacement box reads the file.
TEST(MeasuredImportForms, AnAmbiguousHeaderNamesBothColumnsAndTheMappingPicksOne) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    MeasuredImportDialog d;
    ASSERT_TRUE(d.load(
        rigFile(dir, "rig.csv", "Time [s],Crosshead [mm],Extensometer [mm],Load [N]", -1, true)));
    EXPECT_FALSE(d.model().ok());
    const QString error = d.model().error();
    EXPECT_TRUE(error.contains(QStringLiteral("'Crosshead [mm]' (column 2)")))
        << error.toStdString();
    EXPECT_TRUE(error.contains(QStringLiteral("'Extensometer [mm]' (column 3)")));
    QComboBox* combo = d.roleCombo(ColumnRole::Displacement);
    const int index = combo->findText(QStringLiteral("Extensometer [mm]"));
    ASSERT_GT(index, 0);
    combo->setCurrentIndex(index);
    ASSERT_TRUE(d.model().ok()) << d.model().error().toStdString();
    EXPECT_NEAR(d.model().data()->loops.at(0).amplitudeMm, 1.0, 1e-3);
}

}  // namespace
