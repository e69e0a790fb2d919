// SPDX-License-Identifier: MIT
#pragma once
// tessera::util::Progress - the one progress-and-cancel callback of the project.
//
// Long work (bricking, reading a volume, loading DICOM, exporting, the application's background tasks)
// calls it with the fraction done, in [0, 1] and never decreasing; when it returns false the work stops
// at the next point where it can, and says so the way its own header documents (util::Error
// "cancelled", or a result marked cancelled). An empty function means: report nothing, never cancel.
#include <functional>

namespace tessera::util {

using Progress = std::function<bool(double)>;

}  // namespace tessera::util
