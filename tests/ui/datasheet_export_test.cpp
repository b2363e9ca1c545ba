// File > Export Datasheet: the action sits in the File menu, writes the sheet of the design
// shown (its content computed off the GUI thread, its pages drawn by the designer's plots) to
// the file chosen, and is disabled while the design has errors, like the other exports.
#include <QAction>
#include <QApplication>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QTemporaryDir>
#include <QTimer>

#include "pdf_text.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui::test {
namespace {

QAction* datasheetAction(MainWindow& w) {
    return w.findChild<QAction*>(QStringLiteral("action:exportDatasheet"));
}

TEST(DatasheetExport, FileMenuWritesTheSheetOfTheDesignShown) {
    ShownWindow s;
    QAction* action = datasheetAction(s.w);
    ASSERT_NE(action, nullptr);
    // under Export with every other export (issue 25), not under File
    QMenu* file = s.w.menuBar()->actions().front()->menu();
    ASSERT_NE(file, nullptr);
    EXPECT_FALSE(file->actions().contains(action));
    QMenu* exportMenu = nullptr;
    for (QAction* m : s.w.menuBar()->actions())
        if (m->text() == QStringLiteral("E&xport")) exportMenu = m->menu();
    ASSERT_NE(exportMenu, nullptr);
    EXPECT_TRUE(exportMenu->actions().contains(action));
    EXPECT_TRUE(action->isEnabled());

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("sheet.pdf"));
    // answer the save dialog with the path (found by its title: other tests' windows may
    // still be around), typed into its file name field as a user does; after 200 tries the
    // dialog is cancelled so that the test fails instead of hanging
    QTimer answer;
    answer.setInterval(20);
    int tries = 0;
    QObject::connect(&answer, &QTimer::timeout, [&] {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            auto* d = qobject_cast<QFileDialog*>(w);
            if (!d || !d->isVisible() || d->windowTitle() != QStringLiteral("Export datasheet"))
                continue;
            auto* name = d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            if (++tries > 200 || !name) {
                static_cast<QDialog*>(d)->reject();  // public in QDialog, virtual
                continue;
            }
            name->setText(path);
            static_cast<QDialog*>(d)->accept();
        }
    });
    answer.start();
    action->trigger();
    answer.stop();
    ASSERT_LE(tries, 200) << "the save dialog was not answered";
    ASSERT_TRUE(waitUntil([&] { return QFile::exists(path); }, 30000));
    QFile pdf(path);
    ASSERT_TRUE(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    EXPECT_TRUE(bytes.startsWith("%PDF-1.4"));
    const std::vector<std::string> lines =
        bushing::test::pdf::lines(bushing::test::pdf::text(path.toStdString()));
    EXPECT_TRUE(bushing::test::pdf::hasLine(lines, s.w.presenter()->design().name));
    EXPECT_TRUE(
        bushing::test::pdf::hasLine(lines, "Plots of direction x = y, rubber, routine exact"));
    EXPECT_EQ(bushing::test::pdf::pageCount(path.toStdString()), 2);
}

TEST(DatasheetExport, IsDisabledWhileTheDesignHasErrors) {
    ShownWindow s;
    QAction* action = datasheetAction(s.w);
    ASSERT_NE(action, nullptr);
    s.w.presenter()->setValue("calibration.k_dyn", 800.0);  // below K_qs: an error
    s.settle();
    EXPECT_FALSE(action->isEnabled());
    EXPECT_TRUE(action->toolTip().contains(QStringLiteral("disabled")));
}

}  // namespace
}  // namespace bushing::ui::test
