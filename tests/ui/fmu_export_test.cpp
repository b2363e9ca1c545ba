// Export > FMU: the action sits in the Export menu beside the Adams exports, suggests a file
// named after the design, writes the FMU bushing-cli export --format fmu writes (the zip's
// modelDescription.xml, linux64 binary, design and datasheet), in SI units unless the mm-N-s
// filter is chosen, leaves nothing beside it, and refuses a design with errors with the
// validity message.
#include <zip.h>  // (this test is built where the FMU export is: fmu/ found libzip)

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTimer>
#include <functional>
#include <map>
#include <string>

#include "bushing/ui/desktop_habits.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui::test {
namespace {

QAction* fmuAction(MainWindow& w) {
    return w.findChild<QAction*>(QStringLiteral("action:exportFmu"));
}

// The zip's entries and their contents.
std::map<std::string, std::string> zipEntries(const QString& path) {
    std::map<std::string, std::string> entries;
    int err = 0;
    zip_t* z = zip_open(path.toStdString().c_str(), ZIP_RDONLY, &err);
    if (!z) return entries;
    const zip_int64_t n = zip_get_num_entries(z, 0);
    for (zip_int64_t i = 0; i < n; ++i) {
        zip_stat_t st;
        if (zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) != 0) continue;
        std::string data(static_cast<std::size_t>(st.size), '\0');
        zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
        if (f) {
            zip_fread(f, data.data(), st.size);
            zip_fclose(f);
        }
        entries[st.name] = data;
    }
    zip_close(z);
    return entries;
}

// The unit modelDescription.xml declares for variable `name`.
std::string unitOf(const std::string& xml, const std::string& name) {
    const auto at = xml.find("name=\"" + name + "\"");
    if (at == std::string::npos) return "(no " + name + ")";
    const auto end = xml.find("</ScalarVariable>", at);
    const auto unit = xml.find("unit=\"", at);
    if (unit == std::string::npos || unit > end) return "(none)";
    return xml.substr(unit + 6, xml.find('"', unit + 6) - unit - 6);
}

// Answers the dialog titled `title` (found by its title: other tests' windows may still be
// around) as a user does: `answer` gets it; after 200 tries it is rejected so that the
// test fails instead of hanging. Returns whether it was answered.
bool answering(const QString& title, const std::function<void(QDialog&)>& answer,
               const std::function<void()>& trigger) {
    QTimer timer;
    timer.setInterval(20);
    int tries = 0;
    bool answered = false;
    QObject::connect(&timer, &QTimer::timeout, [&] {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            auto* d = qobject_cast<QDialog*>(w);
            if (!d || !d->isVisible() || d->windowTitle() != title) continue;
            if (++tries > 200) {
                d->reject();
                continue;
            }
            answer(*d);
            answered = true;
        }
    });
    timer.start();
    trigger();
    timer.stop();
    return answered;
}

// Triggers Export > FMU and saves as `path` with the name filter `filter` (empty: the
// dialog's default); `suggested` receives the file name the dialog offered.
bool exportFmu(QAction& action, const QString& path, const QString& filter, QString* suggested) {
    return answering(
        QStringLiteral("Export FMU"),
        [&](QDialog& d) {
            auto& dialog = static_cast<QFileDialog&>(d);
            auto* name = dialog.findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            if (!name) return d.reject();
            if (suggested) *suggested = name->text();
            if (!filter.isEmpty()) dialog.selectNameFilter(filter);
            name->setText(path);
            d.accept();
        },
        [&] { action.trigger(); });
}

TEST(FmuExport, ExportMenuWritesTheFmuOfTheDesignShown) {
    ShownWindow s;
    QAction* action = fmuAction(s.w);
    ASSERT_NE(action, nullptr);
    QMenu* exportMenu = nullptr;
    for (QAction* m : s.w.menuBar()->actions())
        if (m->text() == QStringLiteral("E&xport")) exportMenu = m->menu();
    ASSERT_NE(exportMenu, nullptr);
    EXPECT_TRUE(exportMenu->actions().contains(action));
    EXPECT_TRUE(action->isEnabled());

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("front_bushing.fmu"));
    QString suggested;
    ASSERT_TRUE(exportFmu(*action, path, {}, &suggested)) << "the save dialog was not answered";
    // the design's name as the file name, as the other exports suggest it
    const QString stem = fileStemFromName(s.w.presenter()->design().name);
    ASSERT_FALSE(stem.isEmpty());
    EXPECT_EQ(QFileInfo(suggested).fileName(), stem + QStringLiteral(".fmu"));

    ASSERT_TRUE(waitUntil([&] { return QFile::exists(path); }, 60000));
    const std::map<std::string, std::string> zip = zipEntries(path);
    for (const char* entry :
         {"modelDescription.xml", "binaries/linux64/front_bushing.so", "resources/design.json",
          "resources/model.txt", "documentation/index.html", "documentation/datasheet.pdf"})
        EXPECT_EQ(zip.count(entry), 1u) << entry;
    if (zip.count("modelDescription.xml")) {
        const std::string& xml = zip.at("modelDescription.xml");
        EXPECT_NE(xml.find("modelIdentifier=\"front_bushing\""), std::string::npos);
        EXPECT_EQ(unitOf(xml, "dx"), "m");  // SI by default, as bushing-cli's
        EXPECT_EQ(unitOf(xml, "Fx"), "N");
    }
    if (zip.count("resources/design.json")) {
        EXPECT_NE(zip.at("resources/design.json").find(s.w.presenter()->design().name),
                  std::string::npos);
    }
    if (zip.count("binaries/linux64/front_bushing.so")) {
        EXPECT_EQ(zip.at("binaries/linux64/front_bushing.so").substr(0, 4),
                  "\x7f"
                  "ELF");
    }
    if (zip.count("documentation/datasheet.pdf")) {
        EXPECT_EQ(zip.at("documentation/datasheet.pdf").substr(0, 5), "%PDF-");
    }
    // nothing written beside it (the temporary of the atomic write is gone)
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden),
              QStringList{QStringLiteral("front_bushing.fmu")});
}

TEST(FmuExport, TheMillimetreFilterWritesMmNs) {
    ShownWindow s;
    QAction* action = fmuAction(s.w);
    ASSERT_NE(action, nullptr);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("mm.fmu"));
    ASSERT_TRUE(exportFmu(*action, path, QStringLiteral("FMU, mm, N, s (*.fmu)"), nullptr));
    ASSERT_TRUE(waitUntil([&] { return QFile::exists(path); }, 60000));
    const std::map<std::string, std::string> zip = zipEntries(path);
    ASSERT_EQ(zip.count("modelDescription.xml"), 1u);
    EXPECT_EQ(unitOf(zip.at("modelDescription.xml"), "dx"), "mm");
    EXPECT_EQ(unitOf(zip.at("modelDescription.xml"), "vx"), "mm/s");
}

TEST(FmuExport, ADesignWithErrorsIsRefusedWithTheValidityMessage) {
    ShownWindow s;
    QAction* action = fmuAction(s.w);
    ASSERT_NE(action, nullptr);
    s.w.presenter()->setValue("calibration.k_dyn", 800.0);  // below K_qs: an error
    s.settle();
    EXPECT_FALSE(action->isEnabled());
    const QString disabled = QStringLiteral("Export is disabled while the design has errors: ");
    ASSERT_TRUE(action->toolTip().startsWith(disabled)) << action->toolTip().toStdString();
    const QString message = action->toolTip().mid(disabled.size());
    ASSERT_FALSE(message.isEmpty());
    // triggered all the same (a script, a shortcut): refused with the message, no dialog
    action->setEnabled(true);
    QString shown;
    const bool refused = answering(
        QStringLiteral("FMU not written"),
        [&](QDialog& d) {
            shown = static_cast<QMessageBox&>(d).text();
            d.reject();
        },
        [&] { action->trigger(); });
    ASSERT_TRUE(refused) << "no message";
    EXPECT_EQ(shown, QStringLiteral("The design has errors, no FMU written: ") + message);
    EXPECT_EQ(QApplication::activeModalWidget(), nullptr);  // and no save dialog after it
}

}  // namespace
}  // namespace bushing::ui::test
