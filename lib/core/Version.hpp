#pragma once
// Which code this is: the project version and the git commit the build was made from, with
// "-dirty" when the tree had uncommitted changes (cmake/WriteVersion.cmake, run before each build).
// Banners and result files carry it, so that a figure can be traced to the solver that made it.

namespace dfdrl {

const char* buildVersion();

} // namespace dfdrl
