#pragma once
// The FMI 2.0 FMU export: one .fmu (a zip) that runs the design's modelled directions in
// any FMI 2.0 host. Contents: modelDescription.xml (tinyxml2), binaries/linux64/NAME.so
// (and binaries/win64/NAME.dll when given), resources/model.txt (the directions' inputs the
// binary reads), resources/design.json (the design it came from), documentation/index.html
// (the design's summary). The README's "FMU export" section documents the variables.
#include <string>
#include <vector>

#include "bushing/core/design/design.hpp"
#include "bushing/core/export/par_list.hpp"

namespace bushing::fmu {

struct FmuOptions {
    // Inputs and outputs: m-N-s (SI: m, rad, m/s, rad/s, N, N.m; the default) or mm-N-s
    // (mm, rad, mm/s, rad/s, N, N.mm). Parameters are the design's inputs in design units.
    core::UnitSystem units = core::UnitSystem::MNS;
    // NAME: the binaries' file name; empty: the output file's stem, made an identifier.
    std::string modelIdentifier;
    // binaries/linux64/NAME.so: the FMU binary built with the project (fmu/, target
    // bushing_fmu_binary). By default the one installed with the running program
    // (<bin>/../lib/.../bushing-designer/fmu/linux64/bushing_fmu.so, cmake/packaging.cmake),
    // else the build tree's; empty when neither is there (writeFmu then names the paths
    // it looked at, linux64SearchPaths).
    std::string linux64Binary = defaultLinux64Binary();
    // binaries/win64/NAME.dll (the MinGW-w64 build, adams/windows): found as the linux64
    // one (fmu/win64/bushing_fmu.dll); left out when empty.
    std::string win64Binary = defaultWin64Binary();
    // generationDateAndTime (ISO 8601, UTC); empty: now.
    std::string timestamp;
    // documentation/datasheet.pdf, linked from index.html: the design's datasheet as the
    // caller drew it (the UI library draws it: bushing-cli passes its bytes); empty: none.
    std::string datasheetPdf;

    // The first of the search paths that is a file, or "".
    static std::string defaultLinux64Binary();
    static std::string defaultWin64Binary();
    // Where the binaries are looked for, in order: the running program's installation
    // (/proc/self/exe's folder and BUSHING_FMU_INSTALL_RELDIR), then the build tree.
    static std::vector<std::string> linux64SearchPaths();
    static std::vector<std::string> win64SearchPaths();
};

// modelDescription.xml of `d` (the FMI 2.0 schema's elements and attributes).
std::string modelDescriptionXml(const core::Design& d, const FmuOptions& o,
                                const std::string& modelIdentifier);

// Writes the FMU at `path`: the zip built in memory, then written by
// core::writeFileAtomically (a failure leaves no file, or the previous one, never a part of
// an FMU). InputError when the design has no modelled direction, a direction's calibration
// has errors, or a file cannot be read or written.
void writeFmu(const core::Design& d, const FmuOptions& o, const std::string& path);

}  // namespace bushing::fmu
