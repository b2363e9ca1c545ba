#include "bushing/ui/adams_export_dialog.hpp"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QSpinBox>
#include <QTemporaryDir>

#include "bushing/core/export/adams.hpp"
#include "bushing/ui/design_presenter.hpp"
#include "ui_test_support.hpp"

namespace bushing::ui {
namespace {

// The preview is computed off the GUI thread: wait for the current options' text.
::testing::AssertionResult settled(const AdamsExportDialog& d) {
    if (test::waitUntil([&] { return d.previewReady(); }, 20000))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "the preview did not arrive";
}

// The preview is a valid .adm fragment (core reader) carrying the options and the
// par-list of the designed model; Save writes exactly the preview.
TEST(AdamsExportDialog, FieldPreviewParsesBackWithTheOptionsAndTheParList) {
    DesignPresenter presenter;
    AdamsExportDialog dialog(&presenter, AdamsExportDialog::Format::Field);
    dialog.fieldIdSpin()->setValue(40);
    dialog.iMarkerSpin()->setValue(301);
    dialog.jMarkerSpin()->setValue(302);
    dialog.libraryEdit()->setText(QStringLiteral("mylib"));
    ASSERT_TRUE(settled(dialog));
    const QString mm = dialog.previewText();
    ASSERT_FALSE(mm.isEmpty()) << dialog.errorText().toStdString();
    const std::vector<core::AdmStatement> st = core::parseAdm(mm.toStdString(), "preview");
    // one FIELD per modelled direction of the default design, x first
    ASSERT_EQ(st.size(), core::modelledDirections(presenter.design()).size());
    EXPECT_EQ(st[0].name, "FIELD");
    EXPECT_EQ(st[0].id, 40);
    EXPECT_EQ(st[0].arguments.at("I"), "301");
    EXPECT_EQ(st[0].arguments.at("J"), "302");
    EXPECT_NE(st[0].arguments.at("ROUTINE").find("mylib::Fiesub"), std::string::npos);
    const std::vector<double>& par = st[0].userConstants;
    ASSERT_EQ(par.size(), static_cast<std::size_t>(core::kParListLength));
    EXPECT_EQ(par[0], core::kParListVersion);
    EXPECT_EQ(par[3], 1.0);                                 // direction x
    EXPECT_EQ(par[4], 1.0);                                 // mm-N-s
    EXPECT_EQ(par[5], presenter.rubber().elastic.kNPerMm);  // elastic K [N/mm]
    const core::ParList decoded = core::decodeParList(par.data(), static_cast<int>(par.size()));
    EXPECT_EQ(decoded.units, core::UnitSystem::MmNS);

    // m-N-s: stiffness in N/m.
    dialog.unitsCombo()->setCurrentIndex(dialog.unitsCombo()->findText(QStringLiteral("m-N-s")));
    ASSERT_TRUE(settled(dialog));
    const std::vector<core::AdmStatement> m =
        core::parseAdm(dialog.previewText().toStdString(), "preview");
    ASSERT_EQ(m.size(), st.size());
    EXPECT_EQ(m[0].userConstants[4], 2.0);
    EXPECT_NEAR(m[0].userConstants[5], 1000.0 * presenter.rubber().elastic.kNPerMm, 1e-6);

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("b.adm"));
    QString error;
    ASSERT_TRUE(dialog.saveTo(path, &error)) << error.toStdString();
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(QString::fromUtf8(f.readAll()), dialog.previewText());
}

TEST(AdamsExportDialog, BusPreviewHasTheTeimOrbitBlocks) {
    DesignPresenter presenter;
    AdamsExportDialog dialog(&presenter, AdamsExportDialog::Format::Bus);
    ASSERT_TRUE(settled(dialog));
    const QString text = dialog.previewText();
    ASSERT_FALSE(text.isEmpty()) << dialog.errorText().toStdString();
    for (const char* block : {"[MDI_HEADER]", "[UNITS]", "[DAMPING]", "[FX_CURVE]", "[TZ_CURVE]"})
        EXPECT_TRUE(text.contains(QString::fromLatin1(block))) << block;
}

// While the design has an error the preview is empty, the core's message shows, and
// nothing is written.
TEST(AdamsExportDialog, AnInvalidDesignShowsTheValidityMessageAndSavesNothing) {
    DesignPresenter presenter;
    presenter.setValue("calibration.phase_dyn_deg", 3.0);  // below phi_qs = 4 deg
    AdamsExportDialog dialog(&presenter, AdamsExportDialog::Format::Field);
    ASSERT_TRUE(settled(dialog));
    EXPECT_TRUE(dialog.previewText().isEmpty());
    EXPECT_TRUE(dialog.errorText().contains(QStringLiteral("phi_dyn")))
        << dialog.errorText().toStdString();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("b.adm"));
    QString error;
    EXPECT_FALSE(dialog.saveTo(path, &error));
    EXPECT_FALSE(QFile::exists(path));
    presenter.newDesign();
}

// Options changed faster than the preview is computed: the preview that arrives is the
// newest options' (what Save writes), and nothing is saved while it is being computed.
TEST(AdamsExportDialog, ThePreviewFollowsTheNewestOptions) {
    DesignPresenter presenter;
    AdamsExportDialog dialog(&presenter, AdamsExportDialog::Format::Field);
    for (int id = 10; id <= 30; ++id) dialog.fieldIdSpin()->setValue(id);
    EXPECT_FALSE(dialog.previewReady());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("early.adm"));
    QString error;
    EXPECT_FALSE(dialog.saveTo(path, &error));
    EXPECT_FALSE(QFile::exists(path));
    ASSERT_TRUE(settled(dialog));
    const auto st = core::parseAdm(dialog.previewText().toStdString(), "preview");
    ASSERT_FALSE(st.empty());
    EXPECT_EQ(st[0].id, 30);
}

}  // namespace
}  // namespace bushing::ui
