// The library's version, as set by project(gqmesh VERSION ...) in the top-level CMakeLists.txt.
#pragma once

namespace gq {

/// "MAJOR.MINOR.PATCH" of the gqmesh libraries this program is linked with.
const char* version() noexcept;

}  // namespace gq
