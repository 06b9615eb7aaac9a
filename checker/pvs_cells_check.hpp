// Checking the certified PVS of view cells (`psp pvs --cells ... --certify
// DIR`; docs/visible-certificate-format.md, "View cells"): for each
// DIR/cells/C, its cell.pspcell gives the cell's corners, from which the
// checker derives the six face sources itself (core's view_cell_faces,
// make_source); each object K of the cell is VISIBLE by the one face file
// K.face-F.pspquery/.pspvcert whose witness verifies from face F, or HIDDEN
// by all six faces' files, each proved for face F and the same target.
// proofs-notes/visible-certificates.md: why the six faces cover the cell.
#pragma once

#include "checker/pvs_check.hpp"

#include <chrono>
#include <string>

namespace psp::check {

// Checks base + "cells/" (base: DIR with a trailing '/') into v: its
// rejections, counts and per-cell counts; sets v.malformed and v.message
// when there is no cell at all, v.limit_exceeded / v.internal_error and
// v.message when check_visible stopped. The caller writes the summary
// otherwise. Throws only what the checker's own failures throw.
void check_pvs_cells(const Scene& scene, const std::string& base, PvsVerdict& v, double time_limit,
                     std::chrono::steady_clock::time_point start);

}  // namespace psp::check
